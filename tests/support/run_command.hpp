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

}  // namespace mlslice::test
