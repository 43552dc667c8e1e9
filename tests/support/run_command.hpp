#pragma once
// Runs the mlslice binary as a user would, capturing stdout, stderr and the exit status.
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace mlslice::test {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

// Arguments are passed without a shell (fork/exec), so they need no quoting.
CommandResult run_mlslice(const std::vector<std::string>& args);

// The bytes of a file ("" if it does not exist).
std::string slurp(const std::string& path);

// Any program, by absolute path.
CommandResult run_program(const std::string& program, const std::vector<std::string>& args);

// run_mlslice, also counting the process's threads (/proc/PID/task) every 100 µs while it
// runs: the most seen at once. A thread that lives less than the polling period can be
// missed; every parallel stage of mlslice runs far longer.
CommandResult run_mlslice_counting_threads(const std::vector<std::string>& args, std::size_t& max_threads);

}  // namespace mlslice::test
