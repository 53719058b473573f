// The physics step alone, what `scoutsim bench` compares a full tick with: the same
// mechanism stepped with hip torques given in advance (a run's own applied torques,
// replayed tick by tick), without the controller, the native functions, sensing, the
// failure checks or the summary. Replayed at one physics step per tick it follows
// the run exactly, so both loops meet the same contacts.
#pragma once

#include <vector>

#include "engine/model.h"
#include "engine/physics.h"
#include "engine/state.h"

namespace scout {

struct BareRun {
  double wall_s = 0;     // s, stepping only (placing the robot not counted)
  long steps = 0;        // physics steps taken
  double final_x_m = 0;  // m, body position at the end (to check the replay)
  double final_pitch_rad = 0;
};

// A tick's applied hip torque per leg, N m (what the bare loop replays for it).
std::vector<double> applied_torques_nm(const State& tick);

// torque_nm[k][i]: hip torque of leg i over tick k, held for steps_per_tick steps of
// dt_s each.
BareRun run_bare_physics(const Model& model, const InitialPose& pose, double ground_friction,
                         const std::vector<std::vector<double>>& torque_nm, int steps_per_tick,
                         double dt_s);

}  // namespace scout
