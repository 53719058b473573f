#include "engine/touchdown_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/json.h"

namespace scout {

namespace {

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

TouchdownRecorder::TouchdownRecorder(const Model& model) : tracks_(model.legs.size()) {
  for (size_t i = 0; i < model.legs.size(); ++i) {
    Track& t = tracks_[i];
    const std::string& name = model.legs[i].name;
    t.name = name;
    t.leg_channel = "target_leg_" + name + "_deg";
    t.leg_hip_channel = "target_hip_" + name + "_deg";
    for (const LegPair& p : model.pairs)
      if (p.legs[0] == static_cast<int>(i) || p.legs[1] == static_cast<int>(i)) {
        t.pair_channel = "target_leg_" + p.name + "_deg";
        t.pair_hip_channel = "target_hip_" + p.name + "_deg";
      }
  }
}

void TouchdownRecorder::record(const State& s, const Command& cmd) {
  for (size_t i = 0; i < tracks_.size(); ++i) {
    Track& t = tracks_[i];
    const LegState& l = s.legs[i];
    if (l.sensor.phase == LegPhase::flight && !l.toe_contact) t.airborne = true;
    if (!t.airborne || !l.toe_contact) continue;
    t.airborne = false;
    double target = NAN;
    for (const auto& [name, value] : cmd.channels) {
      if (name == t.leg_channel || (!t.pair_channel.empty() && name == t.pair_channel)) {
        target = value;
        t.hip = false;
      } else if (name == t.leg_hip_channel ||
                 (!t.pair_hip_channel.empty() && name == t.pair_hip_channel)) {
        target = value;
        t.hip = true;
      }
    }
    if (!std::isfinite(target)) continue;
    t.seen = true;
    const double achieved = (t.hip ? l.hip_angle_rad : l.leg_angle_rad) * kDeg;
    t.landings.push_back({s.t_s, target, achieved, l.leg_angle_rad * kDeg});
  }
}

std::vector<TouchdownAngles> TouchdownRecorder::finish(double t_from_s) const {
  std::vector<TouchdownAngles> out;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const Track& t = tracks_[i];
    TouchdownAngles a;
    a.leg = t.name;
    a.measured = t.seen;
    a.hip = t.hip;
    a.min_leg_angle_deg = t.landings.empty() ? 0 : 1e9;
    for (const Landing& l : t.landings) {
      a.min_leg_angle_deg = std::min(a.min_leg_angle_deg, l.leg_angle_deg);
      if (l.t_s < t_from_s) continue;
      const double miss = std::abs(l.achieved_deg - l.target_deg);
      ++a.count;
      a.target_mean_deg += l.target_deg;
      a.achieved_mean_deg += l.achieved_deg;
      a.mean_miss_deg += miss;
      a.worst_miss_deg = std::max(a.worst_miss_deg, miss);
    }
    if (a.count) {
      a.target_mean_deg /= a.count;
      a.achieved_mean_deg /= a.count;
      a.mean_miss_deg /= a.count;
    }
    out.push_back(a);
  }
  return out;
}

std::string touchdown_json(const std::vector<TouchdownAngles>& legs) {
  std::string o = "  \"touchdown_angles\": {";
  bool first = true;
  for (const TouchdownAngles& a : legs) {
    if (!a.measured) continue;
    o += std::string(first ? "\n" : ",\n") + "    \"" + a.leg + "\": {\"angle\": \"" +
         (a.hip ? "hip" : "leg") + "\", \"count\": " + std::to_string(a.count) +
         ", \"target_mean_deg\": " + json_number(a.target_mean_deg) +
         ", \"achieved_mean_deg\": " + json_number(a.achieved_mean_deg) +
         ", \"mean_miss_deg\": " + json_number(a.mean_miss_deg) +
         ", \"worst_miss_deg\": " + json_number(a.worst_miss_deg) +
         ", \"min_leg_angle_deg\": " + json_number(a.min_leg_angle_deg) + "}";
    first = false;
  }
  return o + (first ? "},\n" : "\n  },\n");
}

}  // namespace scout
