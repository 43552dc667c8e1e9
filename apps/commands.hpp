#pragma once
// One function per command; each gets the arguments after the command name and returns
// the process exit status (0 success, 1 bad input or usage, 2 internal error, 3 a topology
// check failed: `slice --strict`, `analyze`). Signals are handled in main.cpp (128 + signal).
#include <string>
#include <vector>

namespace mlslice {

using Args = std::vector<std::string>;

int run_info(const Args& args);
int run_sample(const Args& args);
int run_bench(const Args& args);
int run_analyze(const Args& args);
int run_slice(const Args& args);
int run_inspect(const Args& args);

}  // namespace mlslice
