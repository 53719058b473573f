// The scoutsim command line: run, bench, check, stance, plot, view, bench-render and help.
#pragma once

#include <string>
#include <vector>

namespace scout {

// Returns the process exit code: 0 done, 1 the run failed (script error or
// divergence), 2 bad usage, 3 a file could not be loaded. An interrupted run (Ctrl-C)
// writes its outputs and then ends the process by the signal.
int cli_main(const std::vector<std::string>& args);

}  // namespace scout
