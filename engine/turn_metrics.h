// Heading and roll of a 3D run (thesis §2.5.7, §3.4, Figs. 2-32, 2-33, 3-13): how far
// the robot turned, in how many strides, and how its roll oscillation grew. The turn
// is the span of ticks in which the controller logs the channel `turning` as true;
// a stride is one touchdown of every leg (the mean touchdown count of the legs).
#pragma once

#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/time_window.h"

namespace scout {

struct TurnSummary {
  bool measured = false;          // a 3D model (planar runs have no heading)
  double heading_change_deg = 0;  // deg, yaw at the end minus at the start, unwrapped, + left
  double lateral_drift_m = 0;     // m, sideways travel (+ left) from start to end
  double max_abs_roll_deg = 0;    // deg, over the run
  double roll_amplitude_deg = 0;  // deg, roll oscillation over the second half
  // The turn (the controller's `turning` channel); absent when never set.
  bool turned = false;
  double start_s = 0, end_s = 0;   // s, the turn's first tick and the first tick after it
  double strides = 0;              // touchdowns per leg during the turn
  double turn_heading_deg = 0;     // deg, heading change from the turn's start to its end
  double to_90_s = -1;             // s, from the turn's start to |heading change| >= 90 (-1: never)
  double strides_to_90 = -1;       // touchdowns per leg in that time (-1: never)
  double roll_before_deg = 0;      // deg, roll oscillation amplitude over the second before
  double roll_first_half_deg = 0;  // deg, over the first half of the turn
  double roll_second_half_deg = 0;  // deg, over its second half
};

// Follows heading, roll and strides every tick, keeping only what the summary needs:
// the roll over the steady window and over the first turn (memory flat otherwise).
class TurnRecorder {
 public:
  explicit TurnRecorder(const Model& model);
  void record(const State& state, const Command& cmd);
  void finish(TurnSummary& out) const;

 private:
  struct Roll {
    double t_s, roll_deg;
  };
  struct Mark {  // heading and strides at one tick
    double t_s = 0, heading_deg = 0, strides = 0;
  };
  enum class Turn { before, during, after };
  void track_turn(const Mark& now, bool turning, const Roll& roll);

  bool planar_;
  long ticks_ = 0;
  double last_yaw_ = 0, unwrapped_ = 0;
  double first_heading_deg_ = 0, first_lateral_m_ = 0;
  double last_heading_deg_ = 0, last_lateral_m_ = 0;
  double max_abs_roll_deg_ = 0;
  TimeWindow<Roll> steady_;  // the roll over the steady window, and the second before a turn
  Turn turn_ = Turn::before;
  Mark start_, end_, at_90_;
  bool reached_90_ = false;
  std::vector<Roll> turn_roll_;  // from a second before the turn to its end
};

// `  "heading": {...},\n` for summary.json (empty for planar runs), and a sentence
// for the printed paragraph (empty for planar runs).
std::string turn_json(const TurnSummary& s);
std::string turn_sentence(const TurnSummary& s);

}  // namespace scout
