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
template <class Samples>
double amplitude_between(const Samples& roll, double t0, double t1) {
  std::vector<double> tw, yw;
  for (const auto& r : roll)
    if (r.t_s >= t0 && r.t_s < t1) {
      tw.push_back(r.t_s);
      yw.push_back(r.roll_deg);
    }
  if (tw.size() < 3) return 0;
  return oscillation(tw, yw, t0).amplitude;
}

}  // namespace

TurnRecorder::TurnRecorder(const Model& model)
    : planar_(model.planar), steady_(kSteadyWindowS + 1.0) {}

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
  const Mark now{s.t_s, unwrapped_ * kDeg,
                 s.legs.empty() ? 0.0 : double(touchdowns) / s.legs.size()};
  const Roll roll{s.t_s, s.body.roll_rad * kDeg};
  last_heading_deg_ = now.heading_deg;
  last_lateral_m_ = -s.body.pos_m.z();  // engine z points right
  if (ticks_++ == 0) {
    first_heading_deg_ = last_heading_deg_;
    first_lateral_m_ = last_lateral_m_;
  }
  max_abs_roll_deg_ = std::max(max_abs_roll_deg_, std::abs(roll.roll_deg));
  steady_.push(roll);
  track_turn(now, turning, roll);
}

// The turn runs from the first tick logged `turning` to the first tick after it (or
// the run's last tick); the 90-degree mark may come after the turn ends.
void TurnRecorder::track_turn(const Mark& now, bool turning, const Roll& roll) {
  if (turn_ == Turn::before) {
    if (!turning) return;
    turn_ = Turn::during;
    start_ = end_ = now;
    for (const Roll& r : steady_.samples())  // (already holds this tick's)
      if (r.t_s >= now.t_s - 1.0) turn_roll_.push_back(r);
  } else if (turn_ == Turn::during) {
    turn_roll_.push_back(roll);
    end_ = now;
    if (!turning) turn_ = Turn::after;
  }
  if (!reached_90_ && std::abs(now.heading_deg - start_.heading_deg) >= 90.0) {
    reached_90_ = true;
    at_90_ = now;
  }
}

void TurnRecorder::finish(TurnSummary& out) const {
  out = TurnSummary{};
  if (planar_ || ticks_ == 0) return;
  out.measured = true;
  out.heading_change_deg = last_heading_deg_ - first_heading_deg_;
  out.lateral_drift_m = last_lateral_m_ - first_lateral_m_;
  out.max_abs_roll_deg = max_abs_roll_deg_;
  const double t_end = steady_.samples().back().t_s;
  out.roll_amplitude_deg =
      amplitude_between(steady_.samples(), steady_window_start_s(t_end), t_end + 1);
  if (turn_ == Turn::before) return;
  out.turned = true;
  out.start_s = start_.t_s;
  out.end_s = end_.t_s;
  out.strides = end_.strides - start_.strides;
  out.turn_heading_deg = end_.heading_deg - start_.heading_deg;
  if (reached_90_) {
    out.to_90_s = at_90_.t_s - start_.t_s;
    out.strides_to_90 = at_90_.strides - start_.strides;
  }
  const double mid = 0.5 * (out.start_s + out.end_s);
  out.roll_before_deg = amplitude_between(turn_roll_, out.start_s - 1.0, out.start_s);
  out.roll_first_half_deg = amplitude_between(turn_roll_, out.start_s, mid);
  out.roll_second_half_deg = amplitude_between(turn_roll_, mid, out.end_s);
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
