#include "engine/return_map.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <sstream>

#include "engine/error.h"

namespace scout {

Eigen::MatrixXd jacobian(const PerturbedMap& map, const Eigen::VectorXd& steps, int points) {
  const Eigen::Index n = steps.size();
  const MapSample base = map(Eigen::VectorXd::Zero(n));
  Eigen::MatrixXd d_from(n, n), d_to(base.to.size(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<MapSample> samples;  // m = -points..points
    for (int m = -points; m <= points; ++m) {
      Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
      delta[i] = m * steps[i];
      samples.push_back(m == 0 ? base : map(delta));
    }
    // The grid is symmetric, so the mean of m is zero and sum m y_m / sum m^2 is the slope.
    Eigen::VectorXd from_slope = Eigen::VectorXd::Zero(n),
                    to_slope = Eigen::VectorXd::Zero(base.to.size());
    double m2 = 0;
    for (int m = -points; m <= points; ++m) {
      const MapSample& s = samples[static_cast<size_t>(m + points)];
      from_slope += m * s.from;
      to_slope += m * s.to;
      m2 += m * m;
    }
    d_from.col(i) = from_slope / (m2 * steps[i]);
    d_to.col(i) = to_slope / (m2 * steps[i]);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(d_from);
  if (!lu.isInvertible()) {
    std::ostringstream os;
    os << "the perturbations do not move the section state in every direction (rank " << lu.rank()
       << " of " << n << ")";
    throw Error(os.str());
  }
  return d_to * lu.inverse();
}

Eigen::MatrixXd jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& map,
                         const Eigen::VectorXd& x, const Eigen::VectorXd& steps) {
  return jacobian([&](const Eigen::VectorXd& d) { return MapSample{x + d, map(x + d)}; }, steps);
}

Spectrum spectrum(const Eigen::MatrixXd& jacobian) {
  Spectrum s;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(jacobian, false);
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i)
    s.eigenvalues.push_back(solver.eigenvalues()[i]);
  std::stable_sort(s.eigenvalues.begin(), s.eigenvalues.end(),
                   [](const std::complex<double>& a, const std::complex<double>& b) {
                     return std::abs(a) > std::abs(b);
                   });
  s.spectral_radius = s.eigenvalues.empty() ? 0 : std::abs(s.eigenvalues.front());
  s.stable = s.spectral_radius < 1;
  return s;
}

double modulus_change(const Spectrum& a, const Spectrum& b) {
  double worst = 0;
  for (size_t i = 0; i < std::min(a.eigenvalues.size(), b.eigenvalues.size()); ++i)
    worst = std::max(worst, std::abs(std::abs(a.eigenvalues[i]) - std::abs(b.eigenvalues[i])));
  return worst;
}

namespace {

// Largest |a - b| / tolerance over the coordinates, and where.
double worst_ratio(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   const Eigen::VectorXd& tolerance, int& coord) {
  const Eigen::VectorXd r = ((a - b).array().abs() / tolerance.array()).matrix();
  Eigen::Index at = 0;
  const double worst = r.maxCoeff(&at);
  coord = static_cast<int>(at);
  return worst;
}

}  // namespace

Settled settle(const std::vector<Eigen::VectorXd>& states, const Eigen::VectorXd& tolerance,
               int needed) {
  Settled out;
  for (const int period : {1, 2}) {
    int run = 0;
    for (size_t k = period; k < states.size(); ++k) {
      int coord = -1;
      const double ratio = worst_ratio(states[k], states[k - period], tolerance, coord);
      run = ratio <= 1 ? run + 1 : 0;
      if (period == 1) {
        out.worst_ratio = ratio;
        out.worst_coord = coord;
      }
      if (run >= needed) {
        out = {true, static_cast<int>(k), period, ratio, coord};
        return out;
      }
    }
  }
  return out;
}

Eigen::VectorXd newton_fixed_point(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& map, Eigen::VectorXd x,
    const Eigen::VectorXd& steps, double tol, int max_iterations) {
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd residual = map(x) - x;
    if (residual.cwiseAbs().maxCoeff() < tol) return x;
    const Eigen::MatrixXd j = jacobian(map, x, steps);
    const Eigen::MatrixXd a = j - Eigen::MatrixXd::Identity(x.size(), x.size());
    x -= a.fullPivLu().solve(residual);
  }
  std::ostringstream os;
  os << "Newton's method found no fixed point in " << max_iterations << " iterations";
  throw Error(os.str());
}

}  // namespace scout
