// The scoutsim command line: run, bench, check, stance, plot, view, bench-render and help.
#pragma once

#include <string>
#include <vector>

namespace scout {

// Returns the process exit code: 0 done, 1 the run failed (script error or
// divergence), 2 bad usage, 3 a file could not be loaded or written. An interrupted
// run (Ctrl-C) writes its outputs and then ends the process by the signal.
// `output_error`, when given, gets the error's message when the 3 was an output that
// could not be written (a full disk, a folder another run holds): the sweep's workers
// tell such a run, which is not a result, from one that failed.
int cli_main(const std::vector<std::string>& args, std::string* output_error = nullptr);

}  // namespace scout
