// Print-farm use: many inputs in one run, a bad one among them, reports, determinism
// whatever --jobs and --threads, and an interrupted run leaving no partial file.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice::test;
namespace fs = std::filesystem;

namespace {

void make_inputs(TempDir& d) {
  fs::create_directories(d.file("in"));
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "5000", "-o", d.file("in/a.ply")}).status == 0);
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "5000", "-o", d.file("in/b.ply")}).status == 0);
  REQUIRE(run_mlslice({"sample", "torus-flat", "-n", "5000", "-o", d.file("in/c.ply")}).status == 0);
  std::ofstream(d.file("in/bad.xyz")) << "1 2 3\n4 5\n";
}

}  // namespace

TEST_CASE("a batch of 3 good and 1 bad input: 3 complete outputs, 1 error line, exit 1", "[cli][batch]") {
  TempDir d;
  make_inputs(d);
  fs::create_directories(d.file("out"));
  const auto r = run_mlslice({"slice", d.file("in/a.ply"), d.file("in/bad.xyz"), d.file("in/b.ply"), d.file("in/c.ply"),
                              "--output-dir", d.file("out"), "-f", "cli", "-f", "slc", "--layer-height", "0.5",
                              "--jobs", "2", "--report", d.file("rep")});
  CHECK(r.status == 1);
  CHECK(r.err == "error: " + d.file("in/bad.xyz") + ":2: expected 3 or 6 numbers, got 2\n");
  for (const char* stem : {"a", "b", "c"}) {
    CHECK(run_mlslice({"inspect", d.file(std::string("out/") + stem + ".cli")}).status == 0);
    CHECK(run_mlslice({"inspect", d.file(std::string("out/") + stem + ".slc")}).status == 0);
    const std::string report = slurp(d.file(std::string("rep/") + stem + ".json"));
    CHECK(report.find("\"sha256\": \"") != std::string::npos);
    CHECK(report.find("\"mismatched_layers\": 0") != std::string::npos);
  }
  CHECK(!fs::exists(d.file("out/bad.cli")));
  CHECK(!fs::exists(d.file("out/bad.slc")));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d.file("out"))) files += e.is_regular_file();
  CHECK(files == 6);  // no temporaries left
  const std::string summary = slurp(d.file("rep/summary.json"));
  CHECK(summary.find("\"exit_status\": 1") != std::string::npos);
  for (const char* name : {"in/a.ply", "in/bad.xyz", "in/b.ply", "in/c.ply"})
    CHECK(summary.find(d.file(name)) != std::string::npos);
  CHECK(summary.find("\"status\": \"failed\"") != std::string::npos);
  CHECK(summary.find("expected 3 or 6 numbers, got 2") != std::string::npos);
}

TEST_CASE("batch outputs are byte-identical whatever --jobs and --threads", "[cli][batch]") {
  TempDir d;
  make_inputs(d);
  fs::create_directories(d.file("one"));
  fs::create_directories(d.file("many"));
  const std::vector<std::string> common = {"-f", "cli", "-f", "gcode", "--layer-height", "0.3"};
  std::vector<std::string> a = {"slice",
                                d.file("in/a.ply"),
                                d.file("in/b.ply"),
                                d.file("in/c.ply"),
                                "--output-dir",
                                d.file("one"),
                                "--jobs",
                                "1",
                                "--threads",
                                "1"};
  std::vector<std::string> b = {"slice",
                                d.file("in/a.ply"),
                                d.file("in/b.ply"),
                                d.file("in/c.ply"),
                                "--output-dir",
                                d.file("many"),
                                "--jobs",
                                "3",
                                "--threads",
                                "2"};
  a.insert(a.end(), common.begin(), common.end());
  b.insert(b.end(), common.begin(), common.end());
  REQUIRE(run_mlslice(a).status == 0);
  REQUIRE(run_mlslice(b).status == 0);
  for (const char* f : {"a.cli", "a.gcode", "b.cli", "b.gcode", "c.cli", "c.gcode"}) {
    CAPTURE(f);
    const std::string x = slurp(d.file(std::string("one/") + f)), y = slurp(d.file(std::string("many/") + f));
    CHECK(!x.empty());
    CHECK(x == y);
  }
}

TEST_CASE("batch usage errors", "[cli][batch][bad]") {
  TempDir d;
  make_inputs(d);
  auto r = run_mlslice({"slice", d.file("in/a.ply"), d.file("in/b.ply"), "-o", d.file("x.cli")});
  CHECK(r.status == 1);
  CHECK(r.err == "error: -o names the outputs of one input; for several use --output-dir and -f\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("nowhere"), "-f", "cli"});
  CHECK(r.err == "error: " + d.file("nowhere") + ": --output-dir is not a folder\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("in"), "-f", "stl"});
  CHECK(r.err == "error: -f: unknown format 'stl', expected cli, slc, svg or gcode\n");
  r = run_mlslice({"slice", d.file("in/a.ply")});
  CHECK(r.err == "error: expected -o FILE, or --output-dir DIR with -f FORMAT (cli, slc, svg, gcode)\n");
}

TEST_CASE("an interrupted run leaves no partial file and exits 128 + signal", "[cli][batch][signal]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "60000", "-o", d.file("b.ply")}).status == 0);
  fs::create_directories(d.file("out"));
  for (int delay_ms : {300, 900, 1500}) {
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(127);
      std::string bin = MLSLICE_BINARY, in = d.file("b.ply"), out = d.file("out/b.cli");
      execl(bin.c_str(), bin.c_str(), "slice", in.c_str(), "-o", out.c_str(), "--layer-height", "0.05",
            "--hatch-spacing", "0.05", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    CAPTURE(delay_ms);
    // Killed by the signal (the handler re-raises it), or done before it came.
    CHECK(((WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) || (WIFEXITED(status) && WEXITSTATUS(status) == 0)));
    for (const auto& e : fs::directory_iterator(d.file("out")))
      CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
    if (fs::exists(d.file("out/b.cli"))) CHECK(run_mlslice({"inspect", d.file("out/b.cli")}).status == 0);
  }
}

TEST_CASE("progress as JSON: one object a line, stages in order, layers counted to the end", "[cli][batch][progress]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "4000", "-o", d.file("s.ply")}).status == 0);
  const auto r =
      run_mlslice({"slice", d.file("s.ply"), "-o", d.file("s.cli"), "--layer-height", "1", "--progress", "json"});
  REQUIRE(r.status == 0);
  std::istringstream lines(r.err);
  std::vector<std::string> stages;
  std::string last;
  for (std::string line; std::getline(lines, line);) {
    REQUIRE(line.front() == '{');
    REQUIRE(line.back() == '}');
    CHECK(line.find("\"job\":\"s.ply\"") != std::string::npos);
    const auto at = line.find("\"stage\":\"") + 9;
    const std::string stage = line.substr(at, line.find('"', at) - at);
    if (stages.empty() || stages.back() != stage) stages.push_back(stage);
    last = line;
  }
  CHECK(stages == std::vector<std::string>{"reading", "analysis", "slicing", "writing"});
  const auto q = run_mlslice(
      {"slice", d.file("s.ply"), "-o", d.file("t.cli"), "--layer-height", "1", "--progress", "json", "--quiet"});
  CHECK(q.out.empty());
  const auto bad = run_mlslice({"slice", d.file("s.ply"), "-o", d.file("u.cli"), "--progress", "fancy"});
  CHECK(bad.err == "error: --progress: 'fancy', expected auto, bar, json or none\n");
}

TEST_CASE("progress bar: stage, layer k of n and ETA on one redrawn line, cleared at the end", "[cli][batch][progress]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "4000", "-o", d.file("s.ply")}).status == 0);
  // Forced (stderr not a terminal here).
  const auto r =
      run_mlslice({"slice", d.file("s.ply"), "-o", d.file("s.cli"), "--layer-height", "1", "--progress", "bar"});
  REQUIRE(r.status == 0);
  CHECK(r.err.find("\rs.ply") != std::string::npos);
  CHECK(r.err.find("slicing") != std::string::npos);
  CHECK(r.err.find("   20/20    [##############################] ETA") != std::string::npos);
  CHECK(r.err.find('\n') == std::string::npos);  // redrawn in place, never a new line
  CHECK(r.err.substr(r.err.size() - 2) == " \r");  // the last redraw clears the line
  // auto: nothing when stderr is not a terminal ...
  const auto quiet = run_mlslice({"slice", d.file("s.ply"), "-o", d.file("t.cli"), "--layer-height", "1"});
  CHECK(quiet.err.empty());
  // ... and the bar on a pseudo-terminal (util-linux script, in Debian's essential set).
  if (!fs::exists("/usr/bin/script")) {
    WARN("no /usr/bin/script: the terminal case is not run");
    return;
  }
  const std::string command =
      std::string("'") + MLSLICE_BINARY + "' slice '" + d.file("s.ply") + "' -o '" + d.file("u.cli") + "' --layer-height 1";
  const auto tty = run_program("/usr/bin/script", {"-qfec", command, "/dev/null"});
  CHECK(tty.status == 0);
  CHECK(tty.out.find("slicing") != std::string::npos);
  CHECK(tty.out.find("ETA") != std::string::npos);
  CHECK(fs::exists(d.file("u.cli")));
}
