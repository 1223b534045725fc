// `brume-reference diffusion PROBLEM.json [--threads N]`: solves one problem on the solver the
// clouds use and prints {"phi": [...], "cycles": n, "residual": r, ...} (problem_json.hpp has the
// input). phi holds the probes' values in order, or every node (x fastest) without probes.
//
// Exit status: 0 solved to tolerance; 1 bad input (the message names the file and field);
// 2 bad arguments; 3 the tolerance was not reached in max_cycles (the JSON is still printed).
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brume::clouds {

// args: what follows `diffusion` on the command line.
int run_diffusion_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brume::clouds
