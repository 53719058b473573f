#include "engine/log_row.h"

#include <algorithm>
#include <cmath>

#include "engine/log_writer.h"

namespace scout {

namespace {

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

std::vector<std::string> log_channels(const Command& first) {
  std::vector<std::string> names;
  for (const auto& ch : first.channels) names.push_back(ch.first);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> log_columns(const Model& model, const std::vector<std::string>& channels) {
  std::vector<std::string> cols = LogWriter::state_columns(model);
  for (const std::string& c : channels) cols.push_back("ctl_" + c);
  return cols;
}

// In the order of LogWriter::write (tests/log_row_test.cpp compares the two).
void append_log_row(const State& s, const Command& cmd, const std::vector<std::string>& channels,
                    std::vector<double>& row) {
  const BodyState& b = s.body;
  row.insert(
      row.end(),
      {s.t_s, b.pos_m.x(), -b.pos_m.z(), b.pos_m.y(), b.vel_mps.x(), b.vel_mps.y(),
       b.forward_speed_mps, b.pitch_rad * kDeg, b.pitch_rate_radps * kDeg, b.roll_rad * kDeg,
       b.yaw_rad * kDeg, static_cast<double>(s.body_contact), b.geo_speed_mps, b.geo_accel_mps2,
       b.newton_accel_mps2, b.sensed_pitch_rad * kDeg, b.sensed_height_m, b.sensed_speed_mps});
  for (const LegState& l : s.legs)
    row.insert(row.end(), {l.hip_angle_rad * kDeg,
                           l.hip_rate_radps * kDeg,
                           l.leg_angle_rad * kDeg,
                           l.length_m,
                           l.length_rate_mps,
                           l.spring_force_n,
                           static_cast<double>(static_cast<int>(l.sensor.phase)),
                           static_cast<double>(in_stance(l.sensor.phase)),
                           l.command_nm,
                           l.after_slip_nm,
                           l.applied_nm,
                           std::isfinite(l.slip_bounds.lo_nm) ? l.slip_bounds.lo_nm : -1e9,
                           std::isfinite(l.slip_bounds.hi_nm) ? l.slip_bounds.hi_nm : 1e9,
                           l.motor_bounds.lo_nm,
                           l.motor_bounds.hi_nm,
                           static_cast<double>(l.slip_clipped),
                           static_cast<double>(l.motor_clipped),
                           static_cast<double>(l.toe_contact),
                           l.toe_slip_mps,
                           static_cast<double>(l.true_slip),
                           l.hip_accel_radps2,
                           l.geo_speed_mps,
                           l.geo_accel_mps2,
                           static_cast<double>(l.detect.by_hip_rate),
                           static_cast<double>(l.detect.by_acceleration),
                           static_cast<double>(l.detect.recovering),
                           l.recovery_bounds.lo_nm,
                           l.recovery_bounds.hi_nm,
                           l.sensed_hip_rad * kDeg,
                           l.sensed_length_m});
  for (const std::string& name : channels) {
    double v = NAN;
    for (const auto& ch : cmd.channels)
      if (ch.first == name) v = ch.second;
    row.push_back(v);
  }
}

}  // namespace scout
