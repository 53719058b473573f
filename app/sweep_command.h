// `scoutsim sweep SCENARIO --vary NAME=LIST|LO:HI:STEP ... --out DIR`: every
// combination (or --samples N of them) as an ordinary run on the local cores or a
// Dask cluster; DIR/results.csv has a row per run, DIR/sweep.json what was asked.
#pragma once

#include <string>
#include <vector>

namespace scout {

// The arguments after "sweep". Returns the exit status: 0 every run done (failed
// runs are rows), 2 bad usage, 130/143 stopped by SIGINT/SIGTERM (the finished rows
// written; the same command resumes). Throws Error (exit 3) for a missing scenario.
int cmd_sweep(const std::vector<std::string>& args);

}  // namespace scout
