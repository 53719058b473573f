// When a running gait has failed (thesis §2.5.2, Fig. 2-21: "the legs do not have
// enough clearance in order to sweep back inside and prepare for the next landing,
// thus causing the toes to stub"). A gait fails at the first of:
//   - the body touching the ground;
//   - a stub: while its leg sweeps forward in flight, behind the hip, a toe that had
//     left the ground strikes it again for stub_s or longer, or a toe that never left
//     it drags on for drag_s or longer;
//   - a touchdown far behind the hip: the leg lands more than behind_deg behind the
//     vertical (a leg placed for landing is ahead of it);
//   - a pitch beyond the bound at which the raised pair can no longer reach the ground
//     while the other stands: sin(bound) = leg rest length / hip spacing (32.6 deg for
//     Scout II: one hip 0.3 m above the other, nearly a whole leg).
#pragma once

#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/state.h"

namespace scout {

struct FailureConfig {
  bool detect = true;           // look for gait failures (torso contact always counts)
  double stop_after_s = 0.5;    // s, the run goes on this long after a failure; < 0: to its end
  double pitch_limit_deg = -1;  // deg, |pitch| bound; < 0: from the model (see above)
  double behind_deg = 10;       // deg, a touchdown further behind the vertical is a failure
  double stub_s = 0.01;         // s, a strike in forward swing this long is a stub
  double drag_s = 0.05;         // s, a toe dragged from lift-off this long is a stub
  double swing_rate_radps = 1;  // rad/s, a hip turning the toe forward faster is sweeping
};

struct FailureState {
  bool failed = false;
  double time_s = -1;  // s, when the gait failed
  std::string reason;  // what failed, for the summary ("back toe stubbed ...")
  struct Leg {
    double swing_contact_s = 0;          // s, current spell of toe contact in forward swing
    bool cleared = false;                // the toe has left the ground since the leg's lift-off
    double longest_swing_contact_s = 0;  // s, over the run (also when not a failure)
    double min_touchdown_deg = 1e9;      // deg, leg angle at the most-behind touchdown
    LegPhase last = LegPhase::flight;
  };
  std::vector<Leg> legs;
  double max_abs_pitch_deg = 0;  // deg, over the run
};

// The pitch bound in degrees for this model: the config's, or the model's own.
double pitch_limit_deg(const Model& model, const FailureConfig& config);

// Checks one control tick (the state after it). Records the first failure only; the
// per-leg figures go on being collected.
void update_failure(const Model& model, const FailureConfig& config, double dt_s,
                    const State& state, FailureState& failure);

}  // namespace scout
