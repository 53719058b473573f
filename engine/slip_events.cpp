#include "engine/slip_events.h"

namespace scout {

std::vector<Event> flag_events(const std::vector<bool>& flags, long merge_ticks) {
  EventStream events(merge_ticks);
  for (bool f : flags) events.push(f);
  return events.events();
}

void EventStream::push(bool flag) {
  const long i = tick_++;
  if (!flag) return;
  if (!events_.empty() && i - events_.back().last <= merge_ticks_ + 1) {
    events_.back().last = i;
  } else {
    events_.push_back({i, i});
  }
}

namespace {

bool overlaps(const Event& a, const Event& b, long window) {
  return a.first - window <= b.last && b.first <= a.last + window;
}

}  // namespace

DetectionScore score_detections(const std::vector<Event>& truth, const std::vector<Event>& detected,
                                long window) {
  DetectionScore s;
  s.true_events = static_cast<int>(truth.size());
  s.detections = static_cast<int>(detected.size());
  for (const Event& d : detected)
    for (const Event& t : truth)
      if (overlaps(t, d, window)) {
        ++s.true_detections;
        break;
      }
  for (const Event& t : truth)
    for (const Event& d : detected)
      if (overlaps(t, d, window)) {
        ++s.found_events;
        break;
      }
  return s;
}

double DetectionScore::precision() const {
  return detections ? double(true_detections) / detections : 1.0;
}

double DetectionScore::recall() const {
  return true_events ? double(found_events) / true_events : 1.0;
}

}  // namespace scout
