#include "engine/section_run.h"

#include <cmath>
#include <cstdio>

#include "engine/error.h"
#include "engine/runner.h"

namespace scout {

namespace {
constexpr double kMaxToeDip_m = 0.001;  // m, a perturbation may put a toe this far in the ground
}  // namespace

SectionRun::SectionRun(const Scenario& scenario, const Model& model, Controller& controller,
                       SectionKind kind)
    : scenario_(scenario),
      model_(model),
      controller_(controller),
      kind_(kind),
      sim_(make_simulator(scenario, model)),
      failure_cfg_(failure_config(scenario, model)) {
  total_ticks_ = std::lround(scenario.duration_s / sim_.config().control_dt_s);
  controller_.start(model_, sim_.state());
  if (all_toes_up(model_, sim_.state())) flight_start_ = 0;
}

bool SectionRun::time_left() const { return sim_.state().tick < total_ticks_; }

bool SectionRun::tick() {
  while (next_event_ < scenario_.events.size() &&
         scenario_.events[next_event_].t_s <= sim_.state().t_s + 1e-12)
    apply_event(scenario_.events[next_event_++], sim_, controller_);
  const State before = sim_.state();
  sim_.tick(controller_, cmd_);
  const State& now = sim_.state();
  update_failure(model_, failure_cfg_, sim_.config().control_dt_s, now, failure_);
  if (failure_.failed || now.crashed) {
    char at[96];
    std::snprintf(at, sizeof at, " (t = %.3f s)", failure_.failed ? failure_.time_s : now.t_s);
    throw Error("the gait failed: " +
                (failure_.failed ? failure_.reason : std::string("the body touched the ground")) +
                at);
  }
  flight_before_ = flight_start_;
  if (!all_toes_up(model_, now))
    flight_start_ = -1;
  else if (flight_start_ < 0)
    flight_start_ = now.tick;
  crossing_ = find_crossing(model_, kind_, before, now);
  if (crossing_.found) ++crossings_;
  return crossing_.found;
}

void SectionRun::perturb(const Eigen::VectorXd& delta) {
  const double event = section_event(model_, kind_, sim_.state());
  sim_.perturb_mechanism(mechanism_delta(model_, kind_, delta));
  // The tied coordinate keeps the event where it was, so that the crossing stays in the
  // next tick: at front touchdown the height (the toe's clearance moves with it 1:1);
  // at the apex the vertical speed, which no perturbation touches.
  if (kind_ == SectionKind::front_touchdown) {
    MechanismDelta lift;
    lift.y_m = event - section_event(model_, kind_, sim_.state());
    sim_.perturb_mechanism(lift);
  }
  for (size_t i = 0; i < model_.legs.size(); ++i)
    if (sim_.state().legs[i].toe_pos_m.y() < model_.legs[i].toe.radius_m - kMaxToeDip_m)
      throw Error("leg '" + model_.legs[i].name + "' is put into the ground");
}

}  // namespace scout
