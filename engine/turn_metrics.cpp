#include "engine/turn_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/gait_metrics.h"
#include "engine/json.h"

namespace scout {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Roll oscillation amplitude (half the mean peak-to-peak about the window's mean) of
// samples with t0 <= t < t1.
double amplitude_between(const std::vector<double>& t, const std::vector<double>& y, double t0,
                         double t1) {
  const auto a = std::lower_bound(t.begin(), t.end(), t0) - t.begin();
  const auto b = std::lower_bound(t.begin(), t.end(), t1) - t.begin();
  if (b - a < 3) return 0;
  const std::vector<double> tw(t.begin() + a, t.begin() + b), yw(y.begin() + a, y.begin() + b);
  return oscillation(tw, yw, t0).amplitude;
}

}  // namespace

TurnRecorder::TurnRecorder(const Model& model) : planar_(model.planar) {}

void TurnRecorder::record(const State& s, const Command& cmd) {
  if (planar_) return;
  double d = s.body.yaw_rad - last_yaw_;
  if (d > M_PI) d -= 2 * M_PI;
  if (d < -M_PI) d += 2 * M_PI;
  unwrapped_ += d;
  last_yaw_ = s.body.yaw_rad;
  bool turning = false;
  for (const auto& [name, v] : cmd.channels)
    if (name == "turning") turning = v != 0;
  int touchdowns = 0;
  for (const LegState& l : s.legs) touchdowns += l.sensor.touchdowns;
  t_.push_back(s.t_s);
  heading_.push_back(unwrapped_ * kDeg);
  roll_.push_back(s.body.roll_rad * kDeg);
  strides_.push_back(s.legs.empty() ? 0.0 : double(touchdowns) / s.legs.size());
  x_.push_back(s.body.pos_m.x());
  lateral_.push_back(-s.body.pos_m.z());  // engine z points right
  turning_.push_back(turning);
}

void TurnRecorder::finish(TurnSummary& out) const {
  out = TurnSummary{};
  if (planar_ || t_.empty()) return;
  out.measured = true;
  out.heading_change_deg = heading_.back() - heading_.front();
  out.lateral_drift_m = lateral_.back() - lateral_.front();
  for (double r : roll_) out.max_abs_roll_deg = std::max(out.max_abs_roll_deg, std::abs(r));
  out.roll_amplitude_deg = amplitude_between(t_, roll_, 0.5 * t_.back(), t_.back() + 1);

  const auto first = std::find(turning_.begin(), turning_.end(), true);
  if (first == turning_.end()) return;
  const size_t i0 = first - turning_.begin();
  size_t i1 = i0;  // the first tick after the turn, or the last tick of the run
  while (i1 + 1 < turning_.size() && turning_[i1]) ++i1;
  out.turned = true;
  out.start_s = t_[i0];
  out.end_s = t_[i1];
  out.strides = strides_[i1] - strides_[i0];
  out.turn_heading_deg = heading_[i1] - heading_[i0];
  for (size_t i = i0; i < t_.size(); ++i) {
    if (std::abs(heading_[i] - heading_[i0]) >= 90.0) {
      out.to_90_s = t_[i] - t_[i0];
      out.strides_to_90 = strides_[i] - strides_[i0];
      break;
    }
  }
  const double mid = 0.5 * (out.start_s + out.end_s);
  out.roll_before_deg = amplitude_between(t_, roll_, out.start_s - 1.0, out.start_s);
  out.roll_first_half_deg = amplitude_between(t_, roll_, out.start_s, mid);
  out.roll_second_half_deg = amplitude_between(t_, roll_, mid, out.end_s);
}

std::string turn_json(const TurnSummary& s) {
  if (!s.measured) return "";
  std::string o = "  \"heading\": {\"heading_change_deg\": " + json_number(s.heading_change_deg) +
                  ", \"lateral_drift_m\": " + json_number(s.lateral_drift_m) +
                  ", \"max_abs_roll_deg\": " + json_number(s.max_abs_roll_deg) +
                  ", \"roll_amplitude_deg\": " + json_number(s.roll_amplitude_deg) + ", \"turn\": ";
  if (!s.turned) return o + "null},\n";
  return o + "{\"start_s\": " + json_number(s.start_s) + ", \"end_s\": " + json_number(s.end_s) +
         ", \"strides\": " + json_number(s.strides) +
         ", \"heading_change_deg\": " + json_number(s.turn_heading_deg) +
         ", \"to_90_s\": " + (s.to_90_s < 0 ? "null" : json_number(s.to_90_s)) +
         ", \"strides_to_90\": " + (s.strides_to_90 < 0 ? "null" : json_number(s.strides_to_90)) +
         ", \"roll_amplitude_before_deg\": " + json_number(s.roll_before_deg) +
         ", \"roll_amplitude_first_half_deg\": " + json_number(s.roll_first_half_deg) +
         ", \"roll_amplitude_second_half_deg\": " + json_number(s.roll_second_half_deg) + "}},\n";
}

std::string turn_sentence(const TurnSummary& s) {
  if (!s.measured) return "";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                " Heading changed by %.1f deg, lateral drift %.2f m, roll up to %.1f deg.",
                s.heading_change_deg, s.lateral_drift_m, s.max_abs_roll_deg);
  std::string out = buf;
  if (!s.turned) return out;
  std::snprintf(buf, sizeof buf,
                " The turn (t = %.2f-%.2f s, %.1f strides) changed the heading by %.1f deg",
                s.start_s, s.end_s, s.strides, s.turn_heading_deg);
  out += buf;
  if (s.to_90_s >= 0) {
    std::snprintf(buf, sizeof buf, "; 90 deg after %.1f strides (%.2f s)", s.strides_to_90,
                  s.to_90_s);
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "; roll amplitude %.1f deg before it, %.1f and %.1f deg over its halves.",
                s.roll_before_deg, s.roll_first_half_deg, s.roll_second_half_deg);
  return out + buf;
}

}  // namespace scout
