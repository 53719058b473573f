// The return map's linear algebra (engine/return_map.h) on maps whose answer is known
// another way: a linear map with chosen eigenvalues, and a hopper's apex-to-apex map
// built from the analytic stance model and a closed-form flight, checked against
// Richardson-extrapolated forward differences and against the map's own iterates.
#include "engine/return_map.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "engine/error.h"
#include "engine/stance_model.h"

namespace scout {
namespace {

using Vec = Eigen::VectorXd;
using Map = std::function<Vec(const Vec&)>;

// ---- a linear map with known eigenvalues --------------------------------------------

// A = V diag-block(0.8, -0.5, 0.3 +- 0.4i) V^-1: spectral radius 0.8.
Eigen::MatrixXd known_matrix() {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(4, 4);
  d(0, 0) = 0.8;
  d(1, 1) = -0.5;
  d(2, 2) = 0.3, d(2, 3) = 0.4, d(3, 2) = -0.4, d(3, 3) = 0.3;
  Eigen::MatrixXd v(4, 4);
  v << 1, 2, 0, 1, 0, 1, 3, 0, 2, 0, 1, 1, 1, 1, 0, 2;
  return v * d * v.inverse();
}

const Vec kOffset = (Vec(4) << 0.1, -0.2, 0.3, 0.05).finished();

TEST(ReturnMap, LinearMapGivesItsMatrixAndEigenvalues) {
  const Eigen::MatrixXd a = known_matrix();
  const Map map = [&](const Vec& x) -> Vec { return a * x + kOffset; };
  const Vec x = Vec::Constant(4, 0.7), steps = Vec::Constant(4, 1e-3);
  EXPECT_LT((jacobian(map, x, steps) - a).cwiseAbs().maxCoeff(), 1e-9);
  const PerturbedMap sampled = [&](const Vec& d) { return MapSample{x + d, map(x + d)}; };
  EXPECT_LT((jacobian(sampled, steps, 4) - a).cwiseAbs().maxCoeff(), 1e-9);  // the line fit
  const Spectrum s = spectrum(a);
  ASSERT_EQ(s.eigenvalues.size(), 4u);
  EXPECT_NEAR(s.spectral_radius, 0.8, 1e-12);
  EXPECT_NEAR(std::abs(s.eigenvalues[1]), 0.5, 1e-12);  // |0.3 +- 0.4i| = 0.5 and -0.5
  EXPECT_NEAR(std::abs(s.eigenvalues[3]), 0.5, 1e-12);
  EXPECT_TRUE(s.stable);
  EXPECT_FALSE(spectrum(a * 1.3).stable);  // radius 1.04
}

TEST(ReturnMap, APerturbationMeasuredOnTheSectionIsUndone) {
  // The simulated map is perturbed before the section: `from` is not x + delta but
  // B (x + delta) for some flow B. J = D_to D_from^-1 still gives the map's matrix.
  const Eigen::MatrixXd a = known_matrix();
  Eigen::MatrixXd flow = Eigen::MatrixXd::Identity(4, 4);
  flow(0, 1) = 0.3, flow(2, 0) = -0.2;
  const PerturbedMap sampled = [&](const Vec& d) {
    const Vec from = flow * (Vec::Constant(4, 0.2) + d);
    return MapSample{from, a * from + kOffset};
  };
  EXPECT_LT((jacobian(sampled, Vec::Constant(4, 1e-3), 2) - a).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ReturnMap, NewtonFindsTheLinearFixedPoint) {
  const Eigen::MatrixXd a = known_matrix();
  const Map map = [&](const Vec& x) -> Vec { return a * x + kOffset; };
  const Vec expected = (Eigen::MatrixXd::Identity(4, 4) - a).inverse() * kOffset;
  const Vec x = newton_fixed_point(map, Vec::Zero(4), Vec::Constant(4, 1e-3), 1e-12, 5);
  EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ReturnMap, SettlingFindsTheFixedPointAndItsPeriod) {
  const Eigen::MatrixXd a = known_matrix();
  std::vector<Vec> states = {Vec::Zero(4)};
  for (int k = 0; k < 80; ++k) states.push_back(a * states.back() + kOffset);
  const Vec tol = Vec::Constant(4, 1e-6);
  const Settled s = settle(states, tol, 3);
  ASSERT_TRUE(s.found);
  EXPECT_EQ(s.period, 1);
  const Vec expected = (Eigen::MatrixXd::Identity(4, 4) - a).inverse() * kOffset;
  EXPECT_LT((states[s.index] - expected).cwiseAbs().maxCoeff(), 1e-5);
  // Two strides that alternate: settled with period 2, not 1.
  std::vector<Vec> alternating;
  for (int k = 0; k < 10; ++k) alternating.push_back(Vec::Constant(4, k % 2 ? 1.0 : -1.0));
  const Settled two = settle(alternating, tol, 3);
  ASSERT_TRUE(two.found);
  EXPECT_EQ(two.period, 2);
  // A map that grows never settles, and says where it differs most.
  std::vector<Vec> growing = {Vec::Constant(4, 0.01)};
  for (int k = 0; k < 40; ++k) growing.push_back(1.3 * a * growing.back());
  const Settled none = settle(growing, tol, 3);
  EXPECT_FALSE(none.found);
  EXPECT_GT(none.worst_ratio, 1);
  EXPECT_GE(none.worst_coord, 0);
}

TEST(ReturnMap, ALineFitRidesOverSmallJumps) {
  // A sampled-data map jumps a little where an event moves by a tick (docs/stability.md):
  // slope 0.6 plus a staircase of 2e-4 every 1e-3. Central differences of 1e-4 that
  // straddle a jump are off by 2e-4 / 2e-4 = 1; the 4-point line fit over +-4e-4 by
  // 2e-4 (1 + 2 + 3 + 4) / (1e-4 * 60) = 1/3 (the jump weighs less among more points).
  const auto f = [](double x) { return 0.6 * x + 2e-4 * std::floor(x / 1e-3); };
  const double x0 = 0.00095;  // a jump at 0.001
  const PerturbedMap map = [&](const Vec& d) {
    return MapSample{Vec::Constant(1, x0 + d[0]), Vec::Constant(1, f(x0 + d[0]))};
  };
  const double central = jacobian(map, Vec::Constant(1, 1e-4), 1)(0, 0);
  const double fitted = jacobian(map, Vec::Constant(1, 1e-4), 4)(0, 0);
  EXPECT_NEAR(central, 0.6 + 1.0, 1e-9);
  EXPECT_NEAR(fitted, 0.6 + 1.0 / 3, 1e-9);
}

TEST(ReturnMap, SingularPerturbationsAreAnError) {
  const PerturbedMap stuck = [](const Vec& d) {
    return MapSample{Vec::Constant(2, d.sum()), Vec::Constant(2, d.sum())};  // rank 1
  };
  EXPECT_THROW(jacobian(stuck, Vec::Constant(2, 1e-3)), Error);
}

// ---- the analytic hopper -------------------------------------------------------------

// Scout II's mass on one massless leg (stiffer than Scout's, for a short stance) whose
// hip is at the centre of mass, with a constant hip torque in stance. With the hip at
// the centre the pitch does not act on the centre's motion, so the apex state is
// (height, forward speed). The leg lands at gamma = 0.2 rad + 0.15 (vx - 1 m/s) (a
// Raibert-like rule) at its rest length.
StanceParams hopper() {
  StanceParams p;
  p.mass_kg = 24.64;
  p.inertia_kgm2 = 1.24;
  p.hip_m = {0.0, 0.0};
  p.stiffness_npm = 15000;
  p.damping_nspm = 30;
  p.pretension_n = 175;
  p.rest_length_m = 0.323;
  return p;
}

constexpr double kTorque_nm = -2;  // on the leg: sweeps it back, pushes the body forward
constexpr double kStanceDt_s = 1e-4;

double touchdown_angle_rad(double vx) { return 0.2 + 0.15 * (vx - 1.0); }

// Apex (height m, forward speed m/s) to the next apex. Flight in closed form; stance
// by the analytic model, its end found exactly by secant steps on the last step's
// length, so the map is smooth.
Vec hopper_map(const Vec& apex) {
  const StanceParams p = hopper();
  const double g = p.gravity_mps2, gamma = touchdown_angle_rad(apex[1]);
  const double td_height = p.rest_length_m * std::cos(gamma);
  if (apex[0] <= td_height) throw Error("the hopper's toe is in the ground at apex");
  StanceState s;
  s.pos_m = {-p.rest_length_m * std::sin(gamma), td_height};
  s.vel_mps = {apex[1], -std::sqrt(2 * g * (apex[0] - td_height))};
  const auto extension = [&](const StanceState& x) {
    return stance_leg(p, x).length_m - p.rest_length_m;
  };
  StanceState last = s;
  for (int k = 0; k < 20000; ++k) {
    const StanceState next = stance_step(p, last, kTorque_nm, kStanceDt_s);
    if (k > 10 && extension(next) >= 0) {
      double lo = 0, hi = kStanceDt_s;  // the step fraction at which the leg is at rest
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (extension(stance_step(p, last, kTorque_nm, mid)) >= 0 ? hi : lo) = mid;
      }
      const StanceState lift = stance_step(p, last, kTorque_nm, hi);
      const double vy = lift.vel_mps.y();
      if (vy <= 0) throw Error("the hopper lifts off falling");
      return (Vec(2) << lift.pos_m.y() + vy * vy / (2 * g), lift.vel_mps.x()).finished();
    }
    last = next;
  }
  throw Error("the hopper's stance never ends");
}

// The hopper gains speed and loses height hop after hop (no fixed point near), so
// the check is of the Jacobian at an apex: the central differences against forward
// differences at h, h/2 and h/4, Richardson-extrapolated to second order (a different
// formula on different points), and their eigenvalues.
TEST(ReturnMap, HopperJacobianAgreesWithRichardsonExtrapolation) {
  const Vec apex = (Vec(2) << 0.36, 1.0).finished();
  const Vec steps = (Vec(2) << 1e-5, 1e-5).finished();
  const Eigen::MatrixXd j = jacobian(hopper_map, apex, steps);
  const Vec p0 = hopper_map(apex);
  Eigen::MatrixXd richardson = Eigen::MatrixXd::Zero(2, 2);
  const double weight[3] = {1.0 / 3, -2.0, 8.0 / 3};  // D(h), D(h/2), D(h/4)
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 3; ++k) {
      const double h = 4e-4 / (1 << k);
      Vec x = apex;
      x[c] += h;
      richardson.col(c) += weight[k] * (hopper_map(x) - p0) / h;
    }
  }
  EXPECT_LT((j - richardson).cwiseAbs().maxCoeff(), 1e-4 * j.cwiseAbs().maxCoeff()) << j << "\n"
                                                                                    << richardson;
  const Spectrum a = spectrum(j), b = spectrum(richardson);
  EXPECT_LT(modulus_change(a, b), 1e-4 * a.spectral_radius);
  EXPECT_GT(j.cwiseAbs().minCoeff(), 1e-3);  // every entry matters: the map couples both
}

}  // namespace
}  // namespace scout
