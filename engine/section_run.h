// A scenario run, tick by tick, that reports each crossing of a Poincaré section and
// can be perturbed in-process between two ticks: the return map's evaluations
// (engine/stability.h). It applies the scenario's timed events and stops at a gait
// failure, as `scoutsim run` does, but writes no files.
#pragma once

#include <vector>

#include "engine/controller.h"
#include "engine/gait_failure.h"
#include "engine/poincare.h"
#include "engine/scenario.h"
#include "engine/simulator.h"

namespace scout {

class SectionRun {
 public:
  // Starts the controller. Throws ModelError when the start does not fit the model.
  SectionRun(const Scenario& scenario, const Model& model, Controller& controller,
             SectionKind kind);

  // One control tick. Returns true when the section was crossed in it (crossing()).
  // Throws Error naming the time when the gait failed, ScriptError and DivergenceError
  // as a run would.
  bool tick();

  const Crossing& crossing() const { return crossing_; }  // the latest
  int crossings() const { return crossings_; }            // so far
  long ticks() const { return sim_.state().tick; }
  // The tick after which every toe has been in the air (-1: a toe is down now), and
  // its value before the latest tick: the flight that led to a crossing.
  long flight_start_tick() const { return flight_start_; }
  long flight_before_tick() const { return flight_before_; }
  const State& state() const { return sim_.state(); }
  bool time_left() const;  // the scenario's duration is not over

  // Moves the mechanism by `delta` in section coordinates, now (between two ticks).
  void perturb(const Eigen::VectorXd& delta);

 private:
  const Scenario& scenario_;
  const Model& model_;
  Controller& controller_;
  SectionKind kind_;
  Simulator sim_;
  FailureConfig failure_cfg_;
  FailureState failure_;
  Command cmd_;
  size_t next_event_ = 0;
  long total_ticks_ = 0;
  Crossing crossing_;
  int crossings_ = 0;
  long flight_start_ = -1;
  long flight_before_ = -1;
};

}  // namespace scout
