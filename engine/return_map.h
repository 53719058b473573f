// The linear algebra of a return map, whatever computes the map (the simulator through
// engine/section_run.h, or a closed form in tests): the Jacobian by central differences,
// its eigenvalues, a fixed point found by letting the map settle or by Newton's method.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <vector>

namespace scout {

// One evaluation of a map near its base point: the section state the perturbed motion
// crossed first (`from`) and the one it reached a return later (`to`). For a map given
// as a function, `from` is the perturbed point itself; for a simulated gait, perturbed
// a little before the section, it is where the perturbed motion met the section.
struct MapSample {
  Eigen::VectorXd from, to;
};
using PerturbedMap = std::function<MapSample(const Eigen::VectorXd& delta)>;

// Central differences widened into a least-squares line fit, for a map that is only
// piecewise smooth (a sampled-data gait: an event that moves to the next control tick
// makes the map jump by a little, often; docs/stability.md). Column i samples the map
// at m steps[i] e_i for m = -points..points and fits each component of `to` and `from`
// with a line in m: its slope is sum m (y_m - mean y) / (steps[i] sum m^2). Then
// J = D_to D_from^-1. With points = 1 this is the central difference
// (to+ - to-) (from+ - from-)^-1. Throws Error when D_from is singular (a perturbation
// that does not move the section state).
Eigen::MatrixXd jacobian(const PerturbedMap& map, const Eigen::VectorXd& steps, int points = 1);

// The same for a plain map x -> P(x) around x.
Eigen::MatrixXd jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& map,
                         const Eigen::VectorXd& x, const Eigen::VectorXd& steps);

struct Spectrum {
  std::vector<std::complex<double>> eigenvalues;  // largest modulus first
  double spectral_radius = 0;                     // largest |lambda|
  bool stable = false;                            // spectral_radius < 1
};

Spectrum spectrum(const Eigen::MatrixXd& jacobian);

// Largest difference between the moduli of two spectra, eigenvalue by eigenvalue
// (both sorted by modulus): how much a change of step moved them.
double modulus_change(const Spectrum& a, const Spectrum& b);

// Letting the gait settle: the first index k at which the section states have agreed
// with those `period` returns earlier for `needed` returns in a row, each coordinate
// within tolerance[i]. Tries period 1, then 2 (a gait that alternates two strides).
struct Settled {
  bool found = false;
  int index = -1;          // the fixed point's crossing
  int period = 1;          // crossings per return of the map
  double worst_ratio = 0;  // largest |s_k - s_{k-period}| / tolerance over the coordinates at k
  int worst_coord = -1;    // which coordinate (at the last crossing when not found)
};
Settled settle(const std::vector<Eigen::VectorXd>& states, const Eigen::VectorXd& tolerance,
               int needed);

// Newton's method on x = P(x), the Jacobian by central differences with `steps` at
// each iterate. Stops when |P(x) - x| is below tol in every coordinate; throws Error
// when it has not after max_iterations.
Eigen::VectorXd newton_fixed_point(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& map, Eigen::VectorXd x,
    const Eigen::VectorXd& steps, double tol, int max_iterations);

}  // namespace scout
