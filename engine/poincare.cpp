#include "engine/poincare.h"

#include <algorithm>

namespace scout {

namespace {

// Finite-difference steps (docs/stability.md: halving them is part of every report).
constexpr double kAngleStep_rad = 1e-3;
constexpr double kSpeedStep_mps = 5e-3;
constexpr double kPitchRateStep_radps = 2e-2;
constexpr double kHeightStep_m = 2e-4;
constexpr double kHipRateStep_radps = 5e-2;

double toe_clearance_m(const Model& model, const State& state, size_t leg) {
  return state.legs[leg].toe_pos_m.y() - model.legs[leg].toe.radius_m;
}

}  // namespace

double section_event(const Model& model, SectionKind kind, const State& state) {
  if (kind == SectionKind::apex) return state.body.vel_mps.y();
  double lowest = 1e9;
  for (size_t i = 0; i < model.legs.size(); ++i)
    if (model.legs[i].hip_m.x() > 0) lowest = std::min(lowest, toe_clearance_m(model, state, i));
  return lowest;
}

bool parse_section(const std::string& word, SectionKind& kind) {
  if (word == "front-touchdown") {
    kind = SectionKind::front_touchdown;
  } else if (word == "apex") {
    kind = SectionKind::apex;
  } else {
    return false;
  }
  return true;
}

const char* section_name(SectionKind kind) {
  return kind == SectionKind::apex ? "apex" : "front-touchdown";
}

std::vector<SectionCoord> section_coords(const Model& model, SectionKind kind) {
  std::vector<SectionCoord> c;
  if (kind == SectionKind::apex) c.push_back({"height_m", kHeightStep_m});
  c.push_back({"pitch_rad", kAngleStep_rad});
  c.push_back({"vx_mps", kSpeedStep_mps});
  if (kind == SectionKind::front_touchdown) c.push_back({"vy_mps", kSpeedStep_mps});
  c.push_back({"pitch_rate_radps", kPitchRateStep_radps});
  for (const LegModel& leg : model.legs) {
    c.push_back({leg.name + "_hip_rad", kAngleStep_rad});
    c.push_back({leg.name + "_hip_rate_radps", kHipRateStep_radps});
  }
  return c;
}

Eigen::VectorXd section_state(const Model& model, SectionKind kind, const State& state) {
  std::vector<double> v;
  const BodyState& b = state.body;
  if (kind == SectionKind::apex) v.push_back(b.pos_m.y());
  v.push_back(b.pitch_rad);
  v.push_back(b.vel_mps.x());
  if (kind == SectionKind::front_touchdown) v.push_back(b.vel_mps.y());
  v.push_back(b.pitch_rate_radps);
  for (size_t i = 0; i < model.legs.size(); ++i) {
    v.push_back(state.legs[i].hip_angle_rad);
    v.push_back(state.legs[i].hip_rate_radps);
  }
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

MechanismDelta mechanism_delta(const Model& model, SectionKind kind, const Eigen::VectorXd& delta) {
  MechanismDelta d;
  Eigen::Index k = 0;
  if (kind == SectionKind::apex) d.y_m = delta[k++];
  d.pitch_rad = delta[k++];
  d.vx_mps = delta[k++];
  if (kind == SectionKind::front_touchdown) d.vy_mps = delta[k++];
  d.pitch_rate_radps = delta[k++];
  for (size_t i = 0; i < model.legs.size(); ++i) {
    d.hip_rad.push_back(delta[k++]);
    d.hip_rate_radps.push_back(delta[k++]);
  }
  return d;
}

bool all_toes_up(const Model& model, const State& state) {
  for (size_t i = 0; i < model.legs.size(); ++i)
    if (toe_clearance_m(model, state, i) <= 0) return false;
  return true;
}

Crossing find_crossing(const Model& model, SectionKind kind, const State& before,
                       const State& after) {
  Crossing c;
  const double g0 = section_event(model, kind, before), g1 = section_event(model, kind, after);
  if (!(g0 > 0 && g1 <= 0)) return c;
  if (kind == SectionKind::apex && !(all_toes_up(model, before) && all_toes_up(model, after)))
    return c;
  const double a = g0 / (g0 - g1);  // fraction of the tick at which the event is zero
  c.found = true;
  c.t_s = before.t_s + a * (after.t_s - before.t_s);
  c.state = (1 - a) * section_state(model, kind, before) + a * section_state(model, kind, after);
  return c;
}

}  // namespace scout
