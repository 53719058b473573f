#include "engine/model_json.h"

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

}  // namespace

std::string model_json(const Model& model) {
  const BodyModel& b = model.body;
  std::ostringstream o;
  o << "{\n  \"name\": " << json_string(model.name) << ",\n";
  o << "  \"planar\": " << (model.planar ? "true" : "false") << ",\n";
  o << "  \"body\": {" << field("length_m", b.size_m.x()) << ", " << field("height_m", b.size_m.y())
    << ", " << field("width_m", b.size_m.z()) << ", " << field("mass_kg", b.mass_kg) << "},\n";
  o << "  \"legs\": [\n";
  for (size_t i = 0; i < model.legs.size(); ++i)
    o << "    " << leg_json(model.legs[i]) << (i + 1 < model.legs.size() ? "," : "") << "\n";
  o << "  ]\n}\n";
  return o.str();
}

}  // namespace scout
