// The samples of the last `span_s` seconds of a run, oldest first: what the summary's
// steady-state figures are measured over, held in memory that stays flat however long
// the run (a sample older than the span can no longer fall in any window the run ends
// with, so it is dropped as the next one arrives).
#pragma once

#include <deque>

namespace scout {

// Sample: any struct with a `double t_s` member (s, non-decreasing).
template <class Sample>
class TimeWindow {
 public:
  explicit TimeWindow(double span_s) : span_s_(span_s) {}

  void push(const Sample& s) {
    samples_.push_back(s);
    while (samples_.front().t_s < s.t_s - span_s_) samples_.pop_front();
  }
  const std::deque<Sample>& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }
  double span_s() const { return span_s_; }  // s

 private:
  double span_s_;  // s
  std::deque<Sample> samples_;
};

}  // namespace scout
