// Where the legs land against where the controller sent them (thesis §2.5.2: "the
// final outcome of positioning the leg at the desired angle before touchdown was
// achieved"). A controller that places a leg logs its target every tick as the
// channel target_leg_<leg>_deg (the leg angle from the vertical, gamma) or
// target_hip_<leg>_deg (the hip angle, phi), with <leg> a leg's or its pair's name.
// At each touchdown (the toe's first ground contact after the leg sensor said
// flight) the target of that tick is compared with the angle the leg has.
#pragma once

#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/model.h"
#include "engine/state.h"

namespace scout {

struct TouchdownAngles {
  std::string leg;
  bool measured = false;         // a target channel was logged for this leg
  bool hip = false;              // the target is a hip angle (else a leg angle)
  int count = 0;                 // touchdowns in the second half
  double target_mean_deg = 0;    // deg, mean commanded angle at those touchdowns
  double achieved_mean_deg = 0;  // deg, mean angle the leg had
  double mean_miss_deg = 0;      // deg, mean |achieved - target|
  double worst_miss_deg = 0;     // deg, largest |achieved - target|
  double min_leg_angle_deg = 0;  // deg, smallest leg angle at a touchdown (whole run)
};

class TouchdownRecorder {
 public:
  explicit TouchdownRecorder(const Model& model);
  void record(const State& state, const Command& cmd);
  // Statistics over the touchdowns at or after t_from_s.
  std::vector<TouchdownAngles> finish(double t_from_s) const;

 private:
  struct Landing {
    double t_s, target_deg, achieved_deg, leg_angle_deg;
  };
  struct Track {
    std::string name;
    std::string leg_channel, pair_channel;  // "target_leg_<name>_deg" for the leg, its pair
    std::string leg_hip_channel, pair_hip_channel;
    bool airborne = false;  // the sensor said flight since the last landing
    bool seen = false, hip = false;
    std::vector<Landing> landings;
  };
  std::vector<Track> tracks_;
};

std::string touchdown_json(const std::vector<TouchdownAngles>& legs);

}  // namespace scout
