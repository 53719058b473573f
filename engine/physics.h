// The ODE side of the engine: builds bodies, joints and geoms from a Model, applies
// the passive leg forces and the hip torques every physics step, and reads the
// mechanism back into a State. Nothing outside this file sees an ODE pointer.
#pragma once

#include <memory>
#include <vector>

#include "engine/model.h"
#include "engine/state.h"
#include "engine/terrain.h"

namespace scout {

struct InitialPose {
  double x_m = 0;                     // m, forward position of the body
  double height_m = -1;               // m, body centre height (< 0: toes just above ground)
  double pitch_rad = 0;               // rad
  double vx_mps = 0;                  // m/s, forward velocity of every body
  double vy_mps = 0;                  // m/s, vertical velocity
  std::vector<double> hip_angle_rad;  // rad per leg (missing legs: 0)
};

class Physics {
 public:
  // `terrain`: the pieces on the floor (static geoms; patches set a contact's friction).
  Physics(const Model& model, double ground_friction, const Terrain& terrain = Terrain());
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Throws ModelError when the pose puts a toe into the floor, or a toe or the body
  // into a terrain piece (naming it).
  void place(const Model& model, const InitialPose& pose);

  // Reads body and leg kinematics (angles, lengths, rates, spring forces, contacts).
  void sense(const Model& model, State& state) const;

  // One physics step of dt_s with the given hip torques (N m per leg).
  void step(const Model& model, const std::vector<double>& hip_torque_nm, double dt_s);

  // Adds a force (N, world frame) at a point of the body (m, body frame) for the next
  // step() only: ODE clears forces after every step.
  void add_body_force(const Eigen::Vector3d& force_n, const Eigen::Vector3d& point_m);

  // Hip rate of one leg right now, rad/s (cheaper than a full sense()).
  double hip_rate_radps(int leg) const;
  double hip_angle_rad(int leg) const;

  // Count of messages ODE has reported in this process (solver warnings).
  static long solver_messages();

  void set_ground_friction(double friction) { ground_friction_ = friction; }
  double ground_friction() const { return ground_friction_; }
  const Terrain& terrain() const { return terrain_; }

  // Poses for rendering or tests: body index 0 is the torso, then upper and lower
  // segments leg by leg. Position in m, rotation as a row-major 3x3 matrix.
  struct BodyPose {
    Eigen::Vector3d pos_m;
    double rot[9];
  };
  BodyPose pose(int body_index) const;
  int body_count() const;

 private:
  void check_start_clear(const Model& model) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  double ground_friction_;
  Terrain terrain_;
};

// Spring and damper force along the leg, N (compression positive).
double leg_spring_force(const SpringModel& spring, double length_m, double rate_mps);

}  // namespace scout
