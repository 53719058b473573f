#include "engine/model_json.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/json.h"

namespace scout {

namespace {

std::string field(const char* name, double v) {
  return std::string("\"") + name + "\": " + json_number(v);
}

// Engine frame (x forward, y up, z right) to the log frame's names.
std::string hip_json(const Eigen::Vector3d& hip_m) {
  return "{" + field("forward_m", hip_m.x()) + ", " + field("left_m", -hip_m.z()) + ", " +
         field("up_m", hip_m.y()) + "}";
}

std::string leg_json(const LegModel& leg) {
  return "{\"name\": " + json_string(leg.name) + ", \"hip\": " + hip_json(leg.hip_m) + ", " +
         field("rest_length_m", leg.spring.rest_length_m) + ", " +
         field("travel_m", leg.spring.travel_m) + ", " + field("toe_radius_m", leg.toe.radius_m) +
         ", " + field("hip_limit_deg", leg.hip_limit_rad * 180.0 / M_PI) + "}";
}

std::string terrain_json(const Terrain& t) {
  std::ostringstream o;
  o << "  \"terrain\": {\"profile\": [";
  double first = 0, last = 0;
  for (const TerrainPiece& p : t.pieces()) {
    first = std::min(first, p.x_m);
    last = std::max(last, p.x_m + p.length_m);
  }
  const std::vector<ProfilePoint> line = t.profile(first - 50, last + kTerrainReach_m);
  for (size_t i = 0; i < line.size(); ++i)
    o << (i ? ", " : "") << "[" << json_number(line[i].x_m) << ", " << json_number(line[i].y_m)
      << "]";
  o << "], \"patches\": [";
  bool any = false;
  for (const TerrainPiece& p : t.pieces()) {
    if (p.kind != TerrainKind::patch) continue;
    o << (any ? ", " : "") << "{" << field("x0_m", p.x_m) << ", "
      << field("x1_m", p.x_m + p.length_m) << ", " << field("friction", p.friction) << "}";
    any = true;
  }
  o << "]},\n";
  return o.str();
}

}  // namespace

std::string model_json(const Model& model, const Terrain& terrain) {
  const BodyModel& b = model.body;
  std::ostringstream o;
  o << "{\n  \"name\": " << json_string(model.name) << ",\n";
  o << "  \"planar\": " << (model.planar ? "true" : "false") << ",\n";
  if (!terrain.empty()) o << terrain_json(terrain);
  o << "  \"body\": {" << field("length_m", b.size_m.x()) << ", " << field("height_m", b.size_m.y())
    << ", " << field("width_m", b.size_m.z()) << ", " << field("mass_kg", b.mass_kg) << "},\n";
  o << "  \"legs\": [\n";
  for (size_t i = 0; i < model.legs.size(); ++i)
    o << "    " << leg_json(model.legs[i]) << (i + 1 < model.legs.size() ? "," : "") << "\n";
  o << "  ]\n}\n";
  return o.str();
}

}  // namespace scout
