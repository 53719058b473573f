// The mechanism ODE builds from a model: sign conventions, the leg spring, the
// stops and the ground's friction coefficient. Real ODE, real model file.
#include "engine/physics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bindings/model_loader.h"
#include "engine/error.h"
#include "engine/simulator.h"

namespace scout {
namespace {

Model planar() { return load_model("models/scout2_planar.lua", "models/scout2_planar.lua"); }

struct ConstantTorque : Controller {
  std::vector<double> torque_nm;
  void start(const Model&, const State&) override {}
  void tick(const State&, Command& cmd) override { cmd.torque_nm = torque_nm; }
  void set_param(const std::string&, const ParamValue&) override {}
};

Simulator airborne(const Model& m) {
  SimConfig cfg;
  cfg.native.motor_model = false;
  cfg.native.slip_prevention = false;
  cfg.initial.height_m = 2.0;  // far above the ground
  return Simulator(m, cfg);
}

TEST(Physics, PositiveHipTorqueSwingsTheToeForwardAndPitchesTheBodyDown) {
  const Model m = planar();
  Simulator sim = airborne(m);
  ConstantTorque c;
  c.torque_nm = {2.0, 0.0};  // front leg only
  Command cmd;
  for (int k = 0; k < 50; ++k) sim.tick(c, cmd);
  EXPECT_GT(sim.state().legs[0].hip_angle_rad, 0.05);  // toe forward
  EXPECT_LT(sim.state().body.pitch_rad, 0.0);          // reaction: nose down
  EXPECT_NEAR(sim.state().legs[1].leg_angle_rad,
              sim.state().body.pitch_rad + sim.state().legs[1].hip_angle_rad, 1e-12);
}

TEST(Physics, FreeFallKeepsLegsOnTheirStops) {
  const Model m = planar();
  Simulator sim = airborne(m);
  ConstantTorque c;
  c.torque_nm = {0.0, 0.0};
  Command cmd;
  for (int k = 0; k < 200; ++k) sim.tick(c, cmd);
  for (const LegState& leg : sim.state().legs) {
    EXPECT_NEAR(leg.length_m, 0.323, 0.002);  // the pretension holds the lower leg on the stop
    EXPECT_EQ(leg.sensor.phase, LegPhase::flight);
    EXPECT_FALSE(leg.toe_contact);
  }
  // 0.2 s of free fall from rest: v = g t.
  EXPECT_NEAR(sim.state().body.vel_mps.y(), -9.81 * 0.2, 0.01);
}

TEST(Physics, StandingLegsCompressByWeightOverStiffness) {
  // Without pretension, each planar leg carries about half the robot's weight.
  Model m = planar();
  for (LegModel& leg : m.legs) leg.spring.pretension_n = 0;
  SimConfig cfg;
  ConstantTorque c;
  c.torque_nm = {0.0, 0.0};
  Simulator sim(m, cfg);
  Command cmd;
  for (int k = 0; k < 4000; ++k) sim.tick(c, cmd);  // settle: 4 s
  // Load on a spring: body + upper legs (23 + 2 x 0.60 kg) shared by two legs.
  const double load_n = (23.0 + 1.2) * 9.81 / 2;
  for (const LegState& leg : sim.state().legs) {
    EXPECT_NEAR(leg.compression_m, load_n / 3600.0, 0.002);
    EXPECT_NE(leg.sensor.phase, LegPhase::flight);
    EXPECT_TRUE(leg.toe_contact);
    EXPECT_NEAR(leg.toe_slip_mps, 0.0, 1e-3);
  }
  EXPECT_FALSE(sim.state().crashed);
}

// Roll's sign: standing on shorter left legs, the 3D body leans to its left, and
// roll_rad says so with a positive angle (docs/controllers.md).
TEST(Physics, RollIsPositiveLeaningLeft) {
  Model m = load_model("models/scout2.lua", "models/scout2.lua");
  for (LegModel& leg : m.legs)
    if (leg.name.find("left") != std::string::npos) leg.spring.rest_length_m -= 0.06;
  SimConfig cfg;
  cfg.initial.height_m = 0.40;
  ConstantTorque c;
  c.torque_nm.assign(m.legs.size(), 0.0);
  Simulator sim(m, cfg);
  Command cmd;
  for (int k = 0; k < 1500; ++k) sim.tick(c, cmd);
  // Left hips 0.06 m lower across the 0.45 m body would be 7.7 deg; 6.9 deg measured.
  EXPECT_GT(sim.state().body.roll_rad, 4.0 * M_PI / 180) << sim.state().body.roll_rad;
  EXPECT_LT(sim.state().body.roll_rad, 12.0 * M_PI / 180) << sim.state().body.roll_rad;
}

TEST(Physics, FrictionIsACoefficientNotAForce) {
  // A standing robot (legs vertical) pushed by equal hip torques: the ground takes a
  // horizontal force tau/l = 10 / 0.31 = 32 N per leg against a normal force of about
  // half the weight, 121 N. With mu = 0.45 (limit 54 N) the toes hold; with mu = 0.05
  // (limit 6 N) they slide. Were mu a force bound in newtons, both would slide.
  Model m = planar();
  for (LegModel& leg : m.legs) leg.spring.pretension_n = 0;
  for (double mu : {0.45, 0.05}) {
    SimConfig cfg;
    cfg.ground_friction = mu;
    cfg.native.slip_prevention = false;
    cfg.native.motor_model = false;
    Simulator sim(m, cfg);
    ConstantTorque c;
    c.torque_nm = {0.0, 0.0};
    Command cmd;
    for (int k = 0; k < 2000; ++k) sim.tick(c, cmd);
    c.torque_nm = {-10.0, -10.0};
    double max_slip = 0;
    for (int k = 0; k < 30; ++k) {
      sim.tick(c, cmd);
      for (const LegState& leg : sim.state().legs)
        max_slip = std::max(max_slip, std::abs(leg.toe_slip_mps));
    }
    if (mu > 0.4) {
      EXPECT_LT(max_slip, 0.01) << "mu " << mu;
    } else {
      EXPECT_GT(max_slip, 0.05) << "mu " << mu;
    }
  }
}

// ---- placing a full state -----------------------------------------------------------

TEST(Physics, PlacingAPoseWithRatesReadsItBack) {
  const Model m = planar();
  SimConfig cfg;
  InitialPose& p = cfg.initial;
  p = {0.3, 0.6, 0.05, 1.2, -0.4, -2.5, {0.3, -0.2}, {4.0, -3.0}, {0.02, 0.0}, {-0.7, 0.0}};
  const Simulator sim(m, cfg);
  const State& s = sim.state();
  EXPECT_NEAR(s.body.pos_m.x(), 0.3, 1e-12);
  EXPECT_NEAR(s.body.pos_m.y(), 0.6, 1e-12);
  EXPECT_NEAR(s.body.pitch_rad, 0.05, 1e-12);
  EXPECT_NEAR(s.body.vel_mps.x(), 1.2, 1e-12);
  EXPECT_NEAR(s.body.vel_mps.y(), -0.4, 1e-12);
  EXPECT_NEAR(s.body.pitch_rate_radps, -2.5, 1e-12);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.legs[i].hip_angle_rad, p.hip_angle_rad[i], 1e-9) << i;
    EXPECT_NEAR(s.legs[i].hip_rate_radps, p.hip_rate_radps[i], 1e-9) << i;
    EXPECT_NEAR(s.legs[i].compression_m, p.compression_m[i], 1e-9) << i;
    EXPECT_NEAR(s.legs[i].length_rate_mps, p.length_rate_mps[i], 1e-9) << i;
  }
}

TEST(Physics, ACompressionBeyondTheTravelIsRefusedNamingTheLeg) {
  const Model m = planar();
  SimConfig cfg;
  cfg.initial.height_m = 1.0;
  cfg.initial.compression_m = {0.5, 0.0};
  try {
    const Simulator sim(m, cfg);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("initial.compression_m of leg 'front' = 0.5 m"),
              std::string::npos)
        << e.what();
  }
}

// What a return map relies on (engine/section_run.h): a perturbation in flight moves
// the state by what it names and leaves the rest, down to the joints' slack, as it was.
TEST(Physics, APerturbationMovesOnlyWhatItNames) {
  const Model m = planar();
  SimConfig cfg;
  cfg.native.motor_model = false;
  cfg.native.slip_prevention = false;
  cfg.initial.height_m = 1.0;
  cfg.initial.vx_mps = 1.0;
  cfg.initial.pitch_rate_radps = 2.0;
  cfg.initial.hip_rate_radps = {3.0, -1.0};
  Simulator sim(m, cfg);
  ConstantTorque c;
  c.torque_nm = {0.5, -0.3};
  Command cmd;
  for (int k = 0; k < 100; ++k) sim.tick(c, cmd);
  const State before = sim.state();
  MechanismDelta d;
  d.pitch_rad = 0.01;
  d.vx_mps = 0.02;
  d.vy_mps = -0.03;
  d.pitch_rate_radps = 0.4;
  d.hip_rad = {0.05, 0};
  d.hip_rate_radps = {0, -0.6};
  sim.perturb_mechanism(d);
  const State& after = sim.state();
  EXPECT_NEAR(after.body.pitch_rad - before.body.pitch_rad, 0.01, 1e-12);
  EXPECT_NEAR(after.body.vel_mps.x() - before.body.vel_mps.x(), 0.02, 1e-12);
  EXPECT_NEAR(after.body.vel_mps.y() - before.body.vel_mps.y(), -0.03, 1e-12);
  EXPECT_NEAR(after.body.pitch_rate_radps - before.body.pitch_rate_radps, 0.4, 1e-12);
  EXPECT_NEAR(after.body.pos_m.y(), before.body.pos_m.y(), 1e-12);
  EXPECT_NEAR(after.legs[0].hip_angle_rad - before.legs[0].hip_angle_rad, 0.05, 1e-9);
  EXPECT_NEAR(after.legs[1].hip_angle_rad, before.legs[1].hip_angle_rad, 1e-9);
  EXPECT_NEAR(after.legs[0].hip_rate_radps, before.legs[0].hip_rate_radps, 1e-9);
  EXPECT_NEAR(after.legs[1].hip_rate_radps - before.legs[1].hip_rate_radps, -0.6, 1e-9);
  // A leg turned about its hip keeps its length rate, but for its centres' distance off
  // the axis (the joints' slack, some 1e-8 m) times the added turn rate.
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(after.legs[i].length_m, before.legs[i].length_m, 1e-12) << i;
    EXPECT_NEAR(after.legs[i].length_rate_mps, before.legs[i].length_rate_mps, 1e-7) << i;
  }
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

// Planar models are kept in their plane by projection after every step, not by a
// joint (docs/model.md): through stances, touchdowns and a torso landing, every body
// stays in the x-y plane and turns about z only.
TEST(Physics, APlanarModelStaysInItsPlaneThroughContactsWithoutAJoint) {
  const Model m = planar();
  SimConfig cfg;
  cfg.native.motor_model = false;
  cfg.native.slip_prevention = false;
  cfg.initial.height_m = 0.5;
  cfg.initial.vx_mps = 1.0;
  Simulator sim(m, cfg);
  ConstantTorque c;
  c.torque_nm = {3.0, -8.0};  // uneven torques: the body pitches, a leg sweeps
  Command cmd;
  double max_off_plane_m = 0, max_tilt = 0;
  bool had_contact = false;
  for (int k = 0; k < 1500; ++k) {
    sim.tick(c, cmd);
    for (int b = 0; b < sim.physics().body_count(); ++b) {
      const Physics::BodyPose pose = sim.physics().pose(b);
      max_off_plane_m = std::max(max_off_plane_m, std::abs(pose.pos_m.z()));
      // rot is row-major: the z axis of the body is world z, x and y have no z part.
      max_tilt =
          std::max({max_tilt, std::abs(pose.rot[2]), std::abs(pose.rot[5]), std::abs(pose.rot[6]),
                    std::abs(pose.rot[7]), std::abs(pose.rot[8] - 1.0)});
    }
    for (const LegState& leg : sim.state().legs) had_contact |= leg.toe_contact;
  }
  EXPECT_TRUE(had_contact);
  EXPECT_EQ(max_off_plane_m, 0.0);
  EXPECT_LT(max_tilt, 1e-12);
  EXPECT_EQ(sim.state().body.roll_rad, 0.0);
  EXPECT_EQ(sim.state().body.yaw_rad, 0.0);
  EXPECT_LT(sim.state().body.pos_m.y(), 0.5);  // it came down and stands or lies
}

}  // namespace
}  // namespace scout
