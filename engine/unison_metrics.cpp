#include "engine/unison_metrics.h"

#include <algorithm>

#include "engine/json.h"

namespace scout {

UnisonRecorder::UnisonRecorder(const Model& model, double spread_bound_s)
    : was_down_(model.legs.size(), false),
      touched_(model.legs.size(), false),
      legs_(static_cast<int>(model.legs.size())),
      spread_bound_s_(spread_bound_s) {}

void UnisonRecorder::record(const State& s) {
  int down = 0;
  for (int i = 0; i < legs_; ++i) down += s.legs[i].toe_contact ? 1 : 0;
  if (!open_ && down == 0) {
    ++flight_ticks_;
    return;
  }
  if (!open_) {
    cur_ = Phase{};
    cur_.start_s = s.t_s;
    cur_.flight_ticks = flight_ticks_;
    std::fill(touched_.begin(), touched_.end(), false);
    open_ = true;
  }
  if (down == 0) {  // the first tick of the next flight ends the phase
    cur_.end_s = s.t_s;
    cur_.complete = std::all_of(touched_.begin(), touched_.end(), [](bool b) { return b; });
    phases_.push_back(cur_);
    open_ = false;
    flight_ticks_ = 1;
    std::fill(was_down_.begin(), was_down_.end(), false);
    return;
  }
  for (int i = 0; i < legs_; ++i) {
    const bool d = s.legs[i].toe_contact;
    if (d && !touched_[i]) {
      touched_[i] = true;
      cur_.last_touchdown_s = s.t_s;
    }
    if (!d && was_down_[i]) {
      if (cur_.first_liftoff_s < 0) cur_.first_liftoff_s = s.t_s;
      cur_.last_liftoff_s = s.t_s;
    }
    was_down_[i] = d;
  }
  ++cur_.ground_ticks;
  if (down == legs_) {
    ++cur_.all_down_ticks;
    cur_.overlap = true;
  }
}

bool UnisonRecorder::in_unison(const Phase& p) const {
  return p.complete && p.overlap && p.last_touchdown_s - p.start_s <= spread_bound_s_ + 1e-9;
}

UnisonSummary UnisonRecorder::finish(double t_from_s) const {
  UnisonSummary u;
  u.spread_bound_s = spread_bound_s_;
  long ground = 0, all_down = 0, flight = 0;
  for (const Phase& p : phases_) {
    if (p.end_s < t_from_s) continue;
    ++u.phases;
    ground += p.ground_ticks;
    all_down += p.all_down_ticks;
    flight += p.flight_ticks;
    if (!p.complete) continue;
    ++u.complete;
    if (p.overlap) ++u.overlapping;
    if (in_unison(p)) ++u.in_unison;
    const double td = p.last_touchdown_s - p.start_s;
    // The last toe leaves on the first tick of the flight when no toe left before it.
    const double first_lo = p.first_liftoff_s < 0 ? p.end_s : p.first_liftoff_s;
    u.touchdown_spread_mean_s += td;
    u.touchdown_spread_max_s = std::max(u.touchdown_spread_max_s, td);
    u.liftoff_spread_max_s = std::max(u.liftoff_spread_max_s, p.end_s - first_lo);
  }
  if (u.complete) u.touchdown_spread_mean_s /= u.complete;
  if (ground) u.all_down_fraction = static_cast<double>(all_down) / ground;
  if (ground + flight) u.flight_fraction = static_cast<double>(flight) / (ground + flight);
  // Longest stretch: from the start of the first phase in unison to the end of the last
  // of a run of successive ones.
  for (size_t i = 0; i < phases_.size(); ++i) {
    if (!in_unison(phases_[i])) continue;
    size_t j = i;
    while (j + 1 < phases_.size() && in_unison(phases_[j + 1])) ++j;
    const double len = phases_[j].end_s - phases_[i].start_s;
    if (len > u.longest_unison_s) {
      u.longest_unison_s = len;
      u.longest_unison_from_s = phases_[i].start_s;
    }
    i = j;
  }
  return u;
}

std::string unison_json(const UnisonSummary& u) {
  return "  \"unison\": {\"spread_bound_s\": " + json_number(u.spread_bound_s) +
         ", \"phases\": " + std::to_string(u.phases) +
         ", \"complete\": " + std::to_string(u.complete) +
         ", \"overlapping\": " + std::to_string(u.overlapping) +
         ", \"in_unison\": " + std::to_string(u.in_unison) +
         ", \"touchdown_spread_mean_s\": " + json_number(u.touchdown_spread_mean_s) +
         ", \"touchdown_spread_max_s\": " + json_number(u.touchdown_spread_max_s) +
         ", \"liftoff_spread_max_s\": " + json_number(u.liftoff_spread_max_s) +
         ", \"all_down_fraction\": " + json_number(u.all_down_fraction) +
         ", \"flight_fraction\": " + json_number(u.flight_fraction) +
         ", \"longest_unison_s\": " + json_number(u.longest_unison_s) +
         ", \"longest_unison_from_s\": " + json_number(u.longest_unison_from_s) + "},\n";
}

}  // namespace scout
