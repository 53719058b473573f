// log.csv: a header row, then one row per logged control tick. Columns are in the
// log frame (x forward, y left, z up, SI units; angles in degrees as the thesis
// plots them). Per leg `<leg>_...`; controller channels `ctl_<name>`.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/model.h"
#include "engine/state.h"

namespace scout {

// Which optional column groups a log has. The standard set leaves out a group when
// its feature is off for the whole run; `log_all` in a scenario (or --log all) keeps
// every group.
struct LogColumns {
  bool detectors = true;  // the slip detectors' internals (docs/sensors.md)
  bool sensed = true;     // what the modelled sensors read
};

class LogWriter {
 public:
  // Every write is checked: a failure throws OutputError naming the file and the reason.
  LogWriter(const std::string& path, const Model& model, LogColumns columns = {});
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // The first row fixes the controller channels; later new names are dropped.
  void write(const State& state, const Command& cmd);
  // Writes the header if no row was written (a run that stopped at its first tick),
  // flushes and closes the file.
  void finish();
  void flush();
  const std::vector<std::string>& dropped_channels() const { return dropped_; }
  static std::vector<std::string> state_columns(const Model& model, LogColumns columns = {});

  // Writes v as log.csv does, followed by a comma; returns the end. Six decimals with
  // trailing zeros dropped (round half away from zero at 1e-6), or 8 significant
  // digits for |v| >= 1e12, nan and inf. Writes at most kMaxValueChars characters.
  static char* put(char* p, double v);
  static char* put_int(char* p, long v);
  static constexpr size_t kMaxValueChars = 32;  // one formatted value and its comma

 private:
  static constexpr size_t kDrainBytes = 1 << 16;  // rows are written in chunks this size
  static constexpr size_t kNotFound = static_cast<size_t>(-1);

  void header(const Command& cmd);
  double channel_value(const Command& cmd, size_t column);
  void note_dropped(const Command& cmd);
  void put_text(const std::string& text);
  void drain();  // writes the pending rows
  [[noreturn]] void fail();

  std::string path_;
  std::FILE* file_ = nullptr;
  const Model& model_;
  LogColumns columns_;
  std::vector<std::string> channels_;
  std::vector<std::string> dropped_;
  size_t n_columns_ = 0;            // state columns (the channels come after)
  std::vector<size_t> channel_at_;  // where each channel was in the last tick's list
  bool header_done_ = false;
  std::unique_ptr<char[]> pending_;  // formatted rows not yet handed to the file
  size_t pending_bytes_ = 0;
};

}  // namespace scout
