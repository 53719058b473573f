// The Poincaré section of a planar gait (docs/stability.md): where the return map
// samples the motion, and which variables of the state are free there.
//   front touchdown: the first front toe reaches the ground (thesis eq. 2-11). The
//     height is tied to the pitch and the front hip angle by that contact, so it is
//     left out; so is the forward position, which the map does not return.
//   apex: the body's vertical speed falls through zero with every toe in the air. The
//     vertical speed is zero there and left out, with the forward position.
// The legs are in the air at both sections, at full extension against their stops,
// so their lengths are not free either: what is free is the body's pitch, speeds and
// pitch rate (and the height at the apex), and each hip's angle and rate.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/physics.h"
#include "engine/state.h"

namespace scout {

enum class SectionKind { front_touchdown, apex };

bool parse_section(const std::string& word, SectionKind& kind);  // "front-touchdown", "apex"
const char* section_name(SectionKind kind);

// One free variable of the section state.
struct SectionCoord {
  std::string name;  // "pitch_rad", "front_hip_rate_radps"
  double step = 0;   // its finite-difference step, in its unit (docs/stability.md)
};

std::vector<SectionCoord> section_coords(const Model& model, SectionKind kind);

// The free variables of `state`, in the order of section_coords.
Eigen::VectorXd section_state(const Model& model, SectionKind kind, const State& state);

// `delta` (in section coordinates) as a change of the mechanism.
MechanismDelta mechanism_delta(const Model& model, SectionKind kind, const Eigen::VectorXd& delta);

// The section's event: positive before the section, zero or less once it is crossed
// (front touchdown: the lowest front toe's clearance, m; apex: the vertical speed, m/s).
double section_event(const Model& model, SectionKind kind, const State& state);

// True when every toe is off the ground (its lowest point above it).
bool all_toes_up(const Model& model, const State& state);

// Where a tick crossed the section: the state there, interpolated linearly in time
// between the states before and after the tick, so that the map is smooth although
// the crossing falls between ticks.
struct Crossing {
  bool found = false;
  double t_s = 0;         // s, when (between the two ticks)
  Eigen::VectorXd state;  // section coordinates
};

Crossing find_crossing(const Model& model, SectionKind kind, const State& before,
                       const State& after);

}  // namespace scout
