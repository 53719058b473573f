#include "engine/log_row.h"

#include <algorithm>
#include <cmath>

namespace scout {

namespace {

struct DoubleSink {
  std::vector<double>& row;
  void number(double v) { row.push_back(v); }
  void whole(long v) { row.push_back(static_cast<double>(v)); }
};

// Records each value's kind instead of the value.
struct KindSink {
  std::vector<bool>& is_whole;
  void number(double) { is_whole.push_back(false); }
  void whole(long) { is_whole.push_back(true); }
};

}  // namespace

std::vector<bool> log_whole_columns(const State& state, const Model& model, LogColumns groups,
                                    size_t channel_count) {
  std::vector<bool> is_whole;
  KindSink sink{is_whole};
  visit_log_row(state, model, groups, sink);
  is_whole.insert(is_whole.end(), channel_count, false);
  return is_whole;
}

std::vector<std::string> log_channels(const Command& first) {
  std::vector<std::string> names;
  for (const auto& ch : first.channels) names.push_back(ch.first);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> log_columns(const Model& model, LogColumns groups,
                                     const std::vector<std::string>& channels) {
  std::vector<std::string> cols = LogWriter::state_columns(model, groups);
  for (const std::string& c : channels) cols.push_back("ctl_" + c);
  return cols;
}

void append_log_row(const State& s, const Model& model, LogColumns groups, const Command& cmd,
                    const std::vector<std::string>& channels, std::vector<double>& row) {
  DoubleSink sink{row};
  visit_log_row(s, model, groups, sink);
  for (const std::string& name : channels) {
    double v = NAN;
    for (const auto& ch : cmd.channels)
      if (ch.first == name) v = ch.second;
    row.push_back(v);
  }
}

}  // namespace scout
