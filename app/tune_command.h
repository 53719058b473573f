// `scoutsim tune SCENARIO --vary NAME=LO:HI ... --target FIELD=VALUE[±TOL] ...`
// (or --maximize / --minimize FIELD, with --constraint FIELD<=V / >=V): a Latin
// hypercube of runs on every core, then a local search (NLopt's Nelder-Mead) from
// the best one. Writes DIR/history.csv (every run) and DIR/tune.json (the best).
#pragma once

#include <string>
#include <vector>

namespace scout {

// The arguments after "tune". Returns the exit status: 0 searched (see "satisfied"
// in tune.json), 2 bad usage (an unknown field, a bad range: before any run),
// 130/143 stopped (what was found so far written). Throws Error (exit 3) for a
// missing scenario.
int cmd_tune(const std::vector<std::string>& args);

}  // namespace scout
