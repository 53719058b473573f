// The report and stability.json of engine/stability.h.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/json.h"
#include "engine/stability.h"

namespace scout {

namespace {

std::string complex_text(const std::complex<double>& z) {
  char b[64];
  if (std::abs(z.imag()) < 1e-12)
    std::snprintf(b, sizeof b, "%.4f", z.real());
  else
    std::snprintf(b, sizeof b, "%.4f %c %.4fi", z.real(), z.imag() < 0 ? '-' : '+',
                  std::abs(z.imag()));
  return b;
}

std::string eigen_line(const Spectrum& s) {
  std::string out;
  for (const std::complex<double>& z : s.eigenvalues) {
    char b[24];
    std::snprintf(b, sizeof b, " |%.4f|", std::abs(z));
    out += "  " + complex_text(z) + b + "\n";
  }
  return out;
}

std::string json_vector(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + json_number(v[i]);
  return out + "]";
}

std::string json_matrix(const Eigen::MatrixXd& m) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    out += std::string(i ? ",\n    " : "\n    ") + json_vector(m.row(i).transpose());
  return out + "\n  ]";
}

std::string json_spectrum(const Spectrum& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.eigenvalues.size(); ++i)
    out += std::string(i ? ", " : "") + "{\"re\": " + json_number(s.eigenvalues[i].real()) +
           ", \"im\": " + json_number(s.eigenvalues[i].imag()) +
           ", \"abs\": " + json_number(std::abs(s.eigenvalues[i])) + "}";
  return out + "]";
}

}  // namespace

std::string verdict(const StabilityResult& r) {
  const bool a = r.spectrum.stable, b = r.spectrum_half.stable;
  if (a && b) return "Stable: largest |lambda| < 1 at both step sizes";
  if (!a && !b) return "Not stable: largest |lambda| >= 1 at both step sizes";
  return "Not shown stable: the two step sizes disagree on largest |lambda| < 1";
}

std::string stability_report(const StabilityResult& r) {
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b,
                "Section %s: settled at crossing %d (t = %.3f s), %d crossing%s per return "
                "of %.3f s\n",
                section_name(r.section), r.fixed_crossing + 1, r.fixed_time_s, r.period,
                r.period == 1 ? "" : "s", r.return_time_s);
  o << b << "Fixed point (section state; the next return in brackets):\n";
  for (size_t i = 0; i < r.coords.size(); ++i) {
    std::snprintf(b, sizeof b, "  %-24s %12.6g  (%.6g)\n", r.coords[i].name.c_str(),
                  r.fixed_point[static_cast<Eigen::Index>(i)],
                  r.next_state[static_cast<Eigen::Index>(i)]);
    o << b;
  }
  std::snprintf(b, sizeof b,
                "Map evaluated by %d runs, each perturbed %.2f ms before the crossing; a rerun "
                "with no perturbation gives the section states back to %.3g steps\n",
                r.runs, 1e3 * r.perturb_lead_s, r.replace_change);
  o << b;
  std::snprintf(b, sizeof b,
                "Eigenvalues of the Jacobian (line fits over +-%d steps; the steps are in "
                "stability.json):\n",
                r.points);
  o << b << eigen_line(r.spectrum) << "With the steps halved:\n" << eigen_line(r.spectrum_half);
  std::snprintf(b, sizeof b,
                "Largest |lambda| = %.4f (halved steps: %.4f; moduli moved by at most %.3g)\n",
                r.spectrum.spectral_radius, r.spectrum_half.spectral_radius, r.step_change);
  o << b << verdict(r) << "\n";
  return o.str();
}

std::string stability_json(const StabilityResult& r) {
  std::ostringstream o;
  o << "{\n  \"section\": " << json_string(section_name(r.section)) << ",\n  \"coordinates\": [";
  for (size_t i = 0; i < r.coords.size(); ++i)
    o << (i ? ", " : "") << json_string(r.coords[i].name);
  o << "],\n  \"steps\": " << json_vector(r.steps)
    << ",\n  \"fixed_crossing\": " << r.fixed_crossing << ",\n  \"period\": " << r.period
    << ",\n  \"fixed_time_s\": " << json_number(r.fixed_time_s)
    << ",\n  \"return_time_s\": " << json_number(r.return_time_s)
    << ",\n  \"fixed_point\": " << json_vector(r.fixed_point)
    << ",\n  \"next_state\": " << json_vector(r.next_state)
    << ",\n  \"settle_ratio\": " << json_number(r.settle_ratio)
    << ",\n  \"perturb_lead_s\": " << json_number(r.perturb_lead_s)
    << ",\n  \"replace_change_steps\": " << json_number(r.replace_change)
    << ",\n  \"jacobian\": " << json_matrix(r.jacobian)
    << ",\n  \"jacobian_half_steps\": " << json_matrix(r.jacobian_half)
    << ",\n  \"eigenvalues\": " << json_spectrum(r.spectrum)
    << ",\n  \"eigenvalues_half_steps\": " << json_spectrum(r.spectrum_half)
    << ",\n  \"largest_abs_eigenvalue\": " << json_number(r.spectrum.spectral_radius)
    << ",\n  \"largest_abs_eigenvalue_half_steps\": "
    << json_number(r.spectrum_half.spectral_radius)
    << ",\n  \"step_change\": " << json_number(r.step_change)
    << ",\n  \"verdict\": " << json_string(verdict(r))
    << ",\n  \"stable\": " << (r.spectrum.stable && r.spectrum_half.stable ? "true" : "false")
    << ",\n  \"points_per_side\": " << r.points << ",\n  \"runs\": " << r.runs << "\n}\n";
  return o.str();
}

}  // namespace scout
