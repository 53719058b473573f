// A log.csv row in memory, for callers that keep the log rather than write it (the
// Python module): the same columns in the same order, the same quantities in the same
// units, unrounded (log.csv prints six decimals). Both come from visit_log_row
// (engine/log_writer.h). RunOptions::on_log supplies the state and command of every
// logged tick; log_columns_for (engine/runner.h) says which column groups the run has.
#pragma once

#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/log_writer.h"
#include "engine/model.h"
#include "engine/state.h"

namespace scout {

// The controller channels the log keeps, as log.csv does: those of the first logged
// command, sorted by name.
std::vector<std::string> log_channels(const Command& first);

// log.csv's header: the state columns, then `ctl_<name>` per channel.
std::vector<std::string> log_columns(const Model& model, LogColumns groups,
                                     const std::vector<std::string>& channels);

// Which of log_columns are whole numbers (phases, stance and contact flags, counts):
// log.csv prints those without decimals. Controller channels are not (a channel the
// command lacks is NaN). `state` is any state of the run (only its shape is read).
std::vector<bool> log_whole_columns(const State& state, const Model& model, LogColumns groups,
                                    size_t channel_count);

// Appends one row's values to `row` in the order of log_columns (integers as doubles;
// a channel the command lacks is NaN, as in log.csv).
void append_log_row(const State& state, const Model& model, LogColumns groups, const Command& cmd,
                    const std::vector<std::string>& channels, std::vector<double>& row);

}  // namespace scout
