#include "engine/gait_metrics.h"

#include <algorithm>
#include <cmath>

namespace scout {

namespace {

size_t first_at(const std::vector<double>& t, double t_from) {
  return static_cast<size_t>(std::lower_bound(t.begin(), t.end(), t_from) - t.begin());
}

}  // namespace

double steady_window_start_s(double t_end_s) {
  return std::max(0.5 * t_end_s, t_end_s - kSteadyWindowS);
}

Oscillation oscillation(const std::vector<double>& t, const std::vector<double>& y, double t_from) {
  Oscillation out;
  const size_t i0 = first_at(t, t_from);
  const size_t n = y.size();
  if (n < i0 + 3) return out;
  double sum = 0, sum2 = 0;
  for (size_t i = i0; i < n; ++i) sum += y[i];
  out.mean = sum / (n - i0);
  for (size_t i = i0; i < n; ++i) sum2 += (y[i] - out.mean) * (y[i] - out.mean);
  const double band = 0.2 * std::sqrt(sum2 / (n - i0));
  if (band <= 0) return out;

  std::vector<size_t> ups;  // indices of upward crossings
  bool below = y[i0] < out.mean - band;
  for (size_t i = i0 + 1; i < n; ++i) {
    if (below && y[i] > out.mean + band) {
      // Interpolate back to where the signal crossed the mean itself.
      size_t k = i;
      while (k > i0 && y[k - 1] > out.mean) --k;
      ups.push_back(k);
      below = false;
    } else if (!below && y[i] < out.mean - band) {
      below = true;
    }
  }
  if (ups.size() < 2) return out;
  double p2p = 0;
  for (size_t c = 0; c + 1 < ups.size(); ++c) {
    const auto [lo, hi] = std::minmax_element(y.begin() + ups[c], y.begin() + ups[c + 1]);
    p2p += *hi - *lo;
  }
  out.cycles = static_cast<int>(ups.size() - 1);
  out.amplitude = 0.5 * p2p / out.cycles;
  out.period_s = (t[ups.back()] - t[ups.front()]) / out.cycles;
  return out;
}

double mean_rate(const std::vector<double>& t, const std::vector<double>& x, double t_from) {
  const size_t i0 = first_at(t, t_from);
  if (x.size() < 2 || i0 + 1 >= x.size()) return 0;
  return (x.back() - x[i0]) / (t.back() - t[i0]);
}

}  // namespace scout
