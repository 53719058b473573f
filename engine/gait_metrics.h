// Measures of a gait from time series: mean speed, pitch amplitude and period, the
// way the thesis reads them off its figures (Fig. 2-17: "amplitude of 6.5 degrees
// and a period of 0.29 seconds").
#pragma once

#include <vector>

namespace scout {

// The steady-state figures of a run are measured over its second half, but never over
// more than its last kSteadyWindowS: an hour-long run is judged on its last minute,
// and what the summary keeps in memory stays flat however long the run.
constexpr double kSteadyWindowS = 60.0;  // s

// The start of that window for a run whose last sample is at t_end_s.
double steady_window_start_s(double t_end_s);

struct Oscillation {
  double amplitude = 0;  // half the mean peak-to-peak over whole cycles (units of the input)
  double period_s = 0;   // s, mean time between upward crossings of the mean (0: none)
  double mean = 0;       // mean over the window
  int cycles = 0;        // whole cycles found
};

// Oscillation of y(t) over samples with t >= t_from_s. Crossings of the mean use a
// hysteresis band of a fifth of the standard deviation, so ripple does not count.
Oscillation oscillation(const std::vector<double>& t_s, const std::vector<double>& y,
                        double t_from_s);

// (x(end) - x(t_from)) / (t(end) - t_from): mean forward speed, m/s.
double mean_rate(const std::vector<double>& t_s, const std::vector<double>& x, double t_from_s);

}  // namespace scout
