#include "engine/log_writer.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "engine/error.h"

namespace scout {

namespace {

constexpr double kDeg = 180.0 / M_PI;

const char* const kLegColumns[] = {
    "hip_deg",          "hip_rate_dps",   "leg_deg",        "len_m",          "len_rate_mps",
    "spring_n",         "phase",          "stance",         "cmd_nm",         "slip_nm",
    "torque_nm",        "slip_lo_nm",     "slip_hi_nm",     "motor_lo_nm",    "motor_hi_nm",
    "slip_clip",        "motor_clip",     "toe_contact",    "toe_slip_mps",   "true_slip",
    "hip_accel_radps2", "geo_speed_mps",  "geo_accel_mps2", "detect_rate",    "detect_accel",
    "recovering",       "recovery_lo_nm", "recovery_hi_nm", "sensed_hip_deg", "sensed_len_m"};

}  // namespace

std::vector<std::string> LogWriter::state_columns(const Model& model, bool terrain) {
  std::vector<std::string> cols = {"t",
                                   "x",
                                   "y",
                                   "z",
                                   "vx",
                                   "vz",
                                   "forward_mps",
                                   "pitch_deg",
                                   "pitch_rate_dps",
                                   "roll_deg",
                                   "yaw_deg",
                                   "body_contact",
                                   "geo_speed_mps",
                                   "geo_accel_mps2",
                                   "newton_accel_mps2",
                                   "sensed_pitch_deg",
                                   "sensed_height_m",
                                   "sensed_speed_mps"};
  for (const LegModel& leg : model.legs)
    for (const char* c : kLegColumns) cols.push_back(leg.name + "_" + c);
  if (terrain)
    for (const LegModel& leg : model.legs) cols.push_back(leg.name + "_toe_height_m");
  return cols;
}

LogWriter::LogWriter(const std::string& path, const Model& model, const Terrain& terrain)
    : path_(path), model_(model), terrain_(terrain) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
}

LogWriter::~LogWriter() {
  if (file_) std::fclose(file_);
}

void LogWriter::fail() {
  const std::string reason = std::strerror(errno ? errno : EIO);
  std::fclose(file_);
  file_ = nullptr;
  throw OutputError("cannot write " + path_ + ": " + reason);
}

void LogWriter::put_text(const std::string& text) {
  if (!file_) throw OutputError("cannot write " + path_ + ": an earlier write failed");
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail();
}

void LogWriter::flush() {
  if (file_ && std::fflush(file_) != 0) fail();
}

void LogWriter::finish() {
  if (!header_done_) header(Command{});
  flush();
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
  }
  file_ = nullptr;
}

void LogWriter::header(const Command& cmd) {
  // Sorted: a script's table order is not stable from one process to the next.
  for (const auto& ch : cmd.channels) channels_.push_back(ch.first);
  std::sort(channels_.begin(), channels_.end());
  std::string line;
  for (const std::string& c : state_columns(model_, !terrain_.empty())) line += c + ",";
  for (const std::string& c : channels_) line += "ctl_" + c + ",";
  line.back() = '\n';
  put_text(line);
  header_done_ = true;
}

// Six decimals, trailing zeros dropped: 1e-6 of every unit logged (m, deg, N m, s)
// is below anything the simulation resolves, and integer formatting is several
// times cheaper than a general floating-point conversion on the 1 kHz path.
void LogWriter::put(double v) {
  if (!std::isfinite(v) || std::abs(v) >= 1e12) {
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 8);
    row_.append(buf, res.ptr);
    row_ += ',';
    return;
  }
  const bool negative = v < 0;
  const auto micro = static_cast<unsigned long long>(std::llround(std::abs(v) * 1e6));
  const unsigned long long whole = micro / 1000000, frac = micro % 1000000;
  char buf[40];
  char* p = buf;
  if (negative && micro != 0) *p++ = '-';
  p = std::to_chars(p, buf + sizeof buf, whole).ptr;
  if (frac != 0) {
    char digits[6];
    unsigned long long f = frac;
    for (int i = 5; i >= 0; --i, f /= 10) digits[i] = static_cast<char>('0' + f % 10);
    int n = 6;
    while (digits[n - 1] == '0') --n;
    *p++ = '.';
    for (int i = 0; i < n; ++i) *p++ = digits[i];
  }
  row_.append(buf, p);
  row_ += ',';
}

void LogWriter::put_int(long v) {
  char buf[24];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  row_.append(buf, res.ptr);
  row_ += ',';
}

void LogWriter::write(const State& s, const Command& cmd) {
  if (!header_done_) header(cmd);
  row_.clear();
  const BodyState& b = s.body;
  put(s.t_s);
  put(b.pos_m.x());
  put(-b.pos_m.z());
  put(b.pos_m.y());
  put(b.vel_mps.x());
  put(b.vel_mps.y());
  put(b.forward_speed_mps);
  put(b.pitch_rad * kDeg);
  put(b.pitch_rate_radps * kDeg);
  put(b.roll_rad * kDeg);
  put(b.yaw_rad * kDeg);
  put_int(s.body_contact);
  put(b.geo_speed_mps);
  put(b.geo_accel_mps2);
  put(b.newton_accel_mps2);
  put(b.sensed_pitch_rad * kDeg);
  put(b.sensed_height_m);
  put(b.sensed_speed_mps);
  for (const LegState& l : s.legs) {
    put(l.hip_angle_rad * kDeg);
    put(l.hip_rate_radps * kDeg);
    put(l.leg_angle_rad * kDeg);
    put(l.length_m);
    put(l.length_rate_mps);
    put(l.spring_force_n);
    put_int(static_cast<int>(l.sensor.phase));
    put_int(in_stance(l.sensor.phase));
    put(l.command_nm);
    put(l.after_slip_nm);
    put(l.applied_nm);
    put(std::isfinite(l.slip_bounds.lo_nm) ? l.slip_bounds.lo_nm : -1e9);
    put(std::isfinite(l.slip_bounds.hi_nm) ? l.slip_bounds.hi_nm : 1e9);
    put(l.motor_bounds.lo_nm);
    put(l.motor_bounds.hi_nm);
    put_int(l.slip_clipped);
    put_int(l.motor_clipped);
    put_int(l.toe_contact);
    put(l.toe_slip_mps);
    put_int(l.true_slip);
    put(l.hip_accel_radps2);
    put(l.geo_speed_mps);
    put(l.geo_accel_mps2);
    put_int(l.detect.by_hip_rate);
    put_int(l.detect.by_acceleration);
    put_int(l.detect.recovering);
    put(l.recovery_bounds.lo_nm);
    put(l.recovery_bounds.hi_nm);
    put(l.sensed_hip_rad * kDeg);
    put(l.sensed_length_m);
  }
  // m, the toe's lowest point above the ground straight below it
  if (!terrain_.empty())
    for (size_t i = 0; i < s.legs.size(); ++i)
      put(s.legs[i].toe_pos_m.y() - model_.legs[i].toe.radius_m -
          terrain_.height_m(s.legs[i].toe_pos_m.x()));
  for (const std::string& name : channels_) {
    double v = NAN;
    for (const auto& ch : cmd.channels)
      if (ch.first == name) v = ch.second;
    put(v);
  }
  for (const auto& ch : cmd.channels)
    if (std::find(channels_.begin(), channels_.end(), ch.first) == channels_.end() &&
        std::find(dropped_.begin(), dropped_.end(), ch.first) == dropped_.end())
      dropped_.push_back(ch.first);
  row_.back() = '\n';
  put_text(row_);
}

}  // namespace scout
