#include "support/run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mlslice::test {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult run_mlslice(const std::vector<std::string>& args) { return run_program(MLSLICE_BINARY, args); }

namespace {

// Starts `program` with stdout and stderr into files of `io`; returns its pid.
pid_t start(const std::string& program, const std::vector<std::string>& args, TempDir& io) {
  const std::string out_path = io.file("stdout"), err_path = io.file("stderr");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (!freopen(out_path.c_str(), "w", stdout) || !freopen(err_path.c_str(), "w", stderr)) _exit(127);
    std::vector<char*> argv;
    std::string binary = program;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

CommandResult finish(int status, TempDir& io) {
  CommandResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(io.file("stdout"));
  r.err = slurp(io.file("stderr"));
  return r;
}

}  // namespace

CommandResult run_mlslice_counting_threads(const std::vector<std::string>& args, std::size_t& max_threads) {
  TempDir io;
  const pid_t pid = start(MLSLICE_BINARY, args, io);
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
  max_threads = 0;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    std::error_code ec;
    std::size_t n = 0;
    for (std::filesystem::directory_iterator it(tasks, ec), end; !ec && it != end; it.increment(ec)) ++n;
    max_threads = std::max(max_threads, n);
    usleep(100);
  }
  return finish(status, io);
}

CommandResult run_program(const std::string& program, const std::vector<std::string>& args) {
  TempDir io;
  const pid_t pid = start(program, args, io);
  int status = 0;
  waitpid(pid, &status, 0);
  return finish(status, io);
}

}  // namespace mlslice::test
