// log.csv: a header row, then one row per logged control tick. Columns are in the
// log frame (x forward, y left, z up, SI units; angles in degrees as the thesis
// plots them). Per leg `<leg>_...`; with terrain, `<leg>_toe_height_m` per leg
// after them; controller channels `ctl_<name>`.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/terrain.h"

namespace scout {

class LogWriter {
 public:
  // Every write is checked: a failure throws OutputError naming the file and the reason.
  // With a non-empty terrain the log adds each toe's height above the local ground.
  LogWriter(const std::string& path, const Model& model, const Terrain& terrain = Terrain());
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
  static std::vector<std::string> state_columns(const Model& model, bool terrain = false);

 private:
  void header(const Command& cmd);
  void put(double v);
  void put_int(long v);
  void put_text(const std::string& text);
  [[noreturn]] void fail();

  std::string path_;
  std::FILE* file_ = nullptr;
  const Model& model_;
  Terrain terrain_;
  std::vector<std::string> channels_;
  std::vector<std::string> dropped_;
  bool header_done_ = false;
  std::string row_;
};

}  // namespace scout
