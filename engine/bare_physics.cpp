#include "engine/bare_physics.h"

#include <chrono>

namespace scout {

std::vector<double> applied_torques_nm(const State& tick) {
  std::vector<double> t;
  t.reserve(tick.legs.size());
  for (const LegState& leg : tick.legs) t.push_back(leg.applied_nm);
  return t;
}

BareRun run_bare_physics(const Model& model, const InitialPose& pose, double ground_friction,
                         const std::vector<std::vector<double>>& torque_nm, int steps_per_tick,
                         double dt_s) {
  Physics physics(model, ground_friction);
  physics.place(model, pose);
  BareRun r;
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::vector<double>& tick : torque_nm)
    for (int k = 0; k < steps_per_tick; ++k) {
      physics.step(model, tick, dt_s);
      ++r.steps;
    }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  State end;
  end.legs.resize(model.legs.size());
  physics.sense(model, end);
  r.final_x_m = end.body.pos_m.x();
  r.final_pitch_rad = end.body.pitch_rad;
  return r;
}

}  // namespace scout
