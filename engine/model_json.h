// model.json: the robot's geometry as a run's output folder keeps it, so that a tool
// reading the folder later (the replay page, `scoutsim view`) draws the robot the run
// simulated, not the model file as it may read by then. Log frame (x forward, y left,
// z up), as log.csv.
#pragma once

#include <string>

#include "engine/model.h"
#include "engine/terrain.h"

namespace scout {

// {"name", "planar", "body": {"length_m", "height_m", "width_m", "mass_kg"},
//  "legs": [{"name", "hip": {"forward_m", "left_m", "up_m"}, "rest_length_m",
//            "travel_m", "toe_radius_m", "hip_limit_deg"}, ...]}
// With terrain, also "terrain": {"profile": [[x_m, z_m], ...] (the ground's outline,
// left to right; two points at a vertical edge), "patches": [{"x0_m", "x1_m",
// "friction"}, ...]}. A flat floor writes no "terrain".
std::string model_json(const Model& model, const Terrain& terrain = Terrain());

}  // namespace scout
