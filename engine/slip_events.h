// Slip events from per-tick flags, and how well a detector found them: a slip event
// is a run of ticks whose flag is set (gaps of up to `merge_ticks` join two runs).
// A detection counts as true when it overlaps a true event widened by `window_ticks`
// on both sides (detectors that difference rates fire a tick or two late).
#pragma once

#include <vector>

namespace scout {

struct Event {
  long first = 0, last = 0;  // tick indices, inclusive
};

std::vector<Event> flag_events(const std::vector<bool>& flags, long merge_ticks);

// The same events built one tick at a time, without keeping the flags: memory grows
// with the events, not with the ticks.
class EventStream {
 public:
  explicit EventStream(long merge_ticks) : merge_ticks_(merge_ticks) {}
  void push(bool flag);  // the next tick's flag
  const std::vector<Event>& events() const { return events_; }

 private:
  long merge_ticks_;
  long tick_ = 0;
  std::vector<Event> events_;
};

struct DetectionScore {
  int true_events = 0;       // slips that happened
  int detections = 0;        // detection events
  int true_detections = 0;   // detections that overlap a slip
  int found_events = 0;      // slips with at least one detection
  double precision() const;  // true_detections / detections (1 when there are none)
  double recall() const;     // found_events / true_events (1 when there are none)
};

DetectionScore score_detections(const std::vector<Event>& truth, const std::vector<Event>& detected,
                                long window_ticks);

}  // namespace scout
