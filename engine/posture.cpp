#include "engine/posture.h"

#include <cmath>
#include <cstdio>

#include "engine/error.h"
#include "engine/json.h"

namespace scout {

namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// The legs a name stands for: one leg, or the two legs of a pair.
std::vector<int> legs_named(const Model& m, const std::string& name) {
  const int i = m.leg_index(name);
  if (i >= 0) return {i};
  for (const LegPair& p : m.pairs)
    if (p.name == name) return {p.legs[0], p.legs[1]};
  throw ModelError("final_posture.hip_deg names no leg or pair '" + name + "' of " + m.source);
}

void within(PostureResult& r, const std::string& what, double value, double wanted, double tol,
            const char* unit) {
  if (std::abs(value - wanted) <= tol) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %.3g %s (wanted %.3g +- %.3g)", what.c_str(), value, unit,
                wanted, tol);
  r.misses.push_back(buf);
}

}  // namespace

PostureResult check_posture(const PostureCheck& c, const Model& model, const State& end) {
  PostureResult r;
  if (!c.declared) return r;
  r.checked = true;
  r.height_m = end.body.pos_m.y();
  r.pitch_deg = end.body.pitch_rad * kDeg;
  r.roll_deg = end.body.roll_rad * kDeg;
  r.body_contact = end.body_contact;
  for (size_t i = 0; i < model.legs.size(); ++i)
    r.hip_deg.emplace_back(model.legs[i].name, end.legs[i].hip_angle_rad * kDeg);

  within(r, "height", r.height_m, c.height_m, c.height_tol_m, "m");
  within(r, "pitch", r.pitch_deg, c.pitch_deg, c.pitch_tol_deg, "deg");
  within(r, "roll", r.roll_deg, 0.0, c.roll_tol_deg, "deg");
  for (const auto& [name, deg] : c.hip_deg)
    for (const int i : legs_named(model, name))
      within(r, model.legs[i].name + " hip", r.hip_deg[i].second, deg, c.hip_tol_deg, "deg");
  if (c.body_contact >= 0 && r.body_contact != (c.body_contact == 1))
    r.misses.push_back(c.body_contact ? "the body is off the ground (wanted resting on it)"
                                      : "the body is on the ground (wanted off it)");
  r.reached = r.misses.empty();
  return r;
}

std::string posture_json(const PostureResult& r) {
  if (!r.checked) return "";
  std::string o = "  \"posture\": {\"reached\": " + std::string(r.reached ? "true" : "false") +
                  ", \"height_m\": " + json_number(r.height_m) +
                  ", \"pitch_deg\": " + json_number(r.pitch_deg) +
                  ", \"roll_deg\": " + json_number(r.roll_deg) +
                  ", \"body_contact\": " + (r.body_contact ? "true" : "false") + ", \"hip_deg\": {";
  for (size_t i = 0; i < r.hip_deg.size(); ++i)
    o += (i ? ", " : "") + quoted(r.hip_deg[i].first) + ": " + json_number(r.hip_deg[i].second);
  o += "}, \"misses\": [";
  for (size_t i = 0; i < r.misses.size(); ++i) o += (i ? ", " : "") + quoted(r.misses[i]);
  return o + "]},\n";
}

std::string posture_sentence(const PostureResult& r) {
  if (!r.checked) return "";
  char buf[256];
  std::snprintf(buf, sizeof buf, " Final posture %s: height %.3f m, pitch %.1f deg, hips",
                r.reached ? "REACHED" : "NOT reached", r.height_m, r.pitch_deg);
  std::string o = buf;
  for (const auto& [name, deg] : r.hip_deg) {
    std::snprintf(buf, sizeof buf, " %s %.0f", name.c_str(), deg);
    o += buf;
  }
  o += " deg";
  for (const std::string& m : r.misses) o += "; " + m;
  return o + ".";
}

}  // namespace scout
