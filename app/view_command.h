// `scoutsim view DIR`: writes DIR/view.html, the replay page of the run in DIR
// (render/view_page.h).
#pragma once

#include <string>
#include <vector>

namespace scout {

// The arguments after "view". Returns the exit status: 0 written, 2 bad usage;
// throws Error (exit 3 in cli_main) for a folder that is not a run's or a damaged log.
int cmd_view(const std::vector<std::string>& args);

// Writes the page for a run that just ended in `dir` and says where, unless `quiet`.
void write_view_after_run(const std::string& dir, bool quiet);

}  // namespace scout
