// model.json: the robot's geometry as a run's output folder keeps it, so that a tool
// reading the folder later (the replay page, `scoutsim view`) draws the robot the run
// simulated, not the model file as it may read by then. Log frame (x forward, y left,
// z up), as log.csv.
#pragma once

#include <string>

#include "engine/model.h"

namespace scout {

// {"name", "planar", "body": {"length_m", "height_m", "width_m", "mass_kg"},
//  "legs": [{"name", "hip": {"forward_m", "left_m", "up_m"}, "rest_length_m",
//            "travel_m", "toe_radius_m", "hip_limit_deg"}, ...]}
std::string model_json(const Model& model);

}  // namespace scout
