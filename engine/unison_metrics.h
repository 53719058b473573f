// Do the legs move in unison (a pronk: thesis §3.3.2, "all four legs work in unison -
// they touch down and lift off simultaneously")? Measured on the toes' true ground
// contact, not on the leg sensors: a preloaded leg can stand on the ground for a while
// before its sensor reads stance.
// A ground phase runs from the first toe to touch the ground after a flight (no toe
// down) to the next flight. In each one, the touchdown spread is the time from the
// first toe's contact to the last toe's, the lift-off spread the time from the first
// toe to leave to the last, and the stances overlap when every toe is down at once at
// some tick. A ground phase in unison has every toe touching down within the spread
// bound, with overlapping stances.
#pragma once

#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/state.h"

namespace scout {

struct UnisonSummary {
  double spread_bound_s = 0.02;        // s, the touchdown spread a phase in unison stays within
  int phases = 0;                      // ground phases ending in the second half
  int complete = 0;                    // of them, with every toe down at some point
  int overlapping = 0;                 // of them, with every toe down at one tick
  int in_unison = 0;                   // of them, complete, overlapping, spread within bound
  double touchdown_spread_mean_s = 0;  // s, over the complete phases of the second half
  double touchdown_spread_max_s = 0;   // s
  double liftoff_spread_max_s = 0;     // s
  double all_down_fraction = 0;        // of the second half's ticks with a toe down, all down
  double flight_fraction = 0;          // of the second half's ticks, no toe down
  double longest_unison_s = 0;         // s, longest stretch of successive phases in unison
  double longest_unison_from_s = 0;    // s, where that stretch starts (first toe down)
};

class UnisonRecorder {
 public:
  explicit UnisonRecorder(const Model& model, double spread_bound_s = 0.02);
  void record(const State& state);
  // Statistics over the phases that end at or after t_from_s (the fractions count their
  // ticks and the flights before them; the longest stretch covers the whole run). A
  // phase still open at the end is left out.
  UnisonSummary finish(double t_from_s) const;

 private:
  struct Phase {
    double start_s = 0, end_s = 0;  // s, first toe down; first tick of the next flight
    double last_touchdown_s = 0;    // s, the last toe's first contact
    double first_liftoff_s = -1;    // s, the first toe to leave (-1: none left before the end)
    double last_liftoff_s = 0;      // s
    bool complete = false, overlap = false;
    long ground_ticks = 0, all_down_ticks = 0;  // ticks with a toe down, with all down
    long flight_ticks = 0;                      // ticks of the flight before this phase
  };
  std::vector<bool> was_down_, touched_;
  int legs_ = 0;
  double spread_bound_s_;
  bool open_ = false;
  Phase cur_;
  long flight_ticks_ = 0;  // ticks since the last phase ended
  std::vector<Phase> phases_;
  bool in_unison(const Phase& p) const;
};

std::string unison_json(const UnisonSummary& u);

}  // namespace scout
