// Print-farm use: many inputs in one run, a bad one among them, reports, determinism
// whatever --jobs and --threads, and an interrupted run leaving no partial file.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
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
  // A file where the folder should be: the one case --output-dir cannot make.
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("in/bad.xyz"), "-f", "cli"});
  CHECK(r.err == "error: " + d.file("in/bad.xyz") + ": cannot create the --output-dir folder (Not a directory)\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("in/bad.xyz/sub"), "-f", "cli"});
  CHECK(r.err == "error: " + d.file("in/bad.xyz/sub") + ": cannot create the --output-dir folder (Not a directory)\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("in"), "-f", "stl"});
  CHECK(r.err == "error: -f: unknown format 'stl', expected cli, slc, svg, gcode, sl1 or sl1s\n");
  r = run_mlslice({"slice", d.file("in/a.ply")});
  CHECK(r.err == "error: expected -o FILE, or --output-dir DIR with -f FORMAT (cli, slc, svg, gcode, sl1, sl1s)\n");
  // PrusaSlicer's output_filename_format: placeholders it cannot replace are errors.
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("o"), "-f", "cli", "--output-filename-format",
                   "{nozle}.gcode"});
  CHECK(r.err == "error: --output-filename-format: unknown placeholder '{nozle}'; known: input_filename_base, "
                 "input_filename and the run's settings (--save lists them)\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("o"), "-f", "cli", "--output-filename-format",
                   "{if layer_height > 0.1}x{endif}"});
  CHECK(r.err == "error: --output-filename-format: '{if layer_height > 0.1}' is an expression; only placeholders "
                 "of one key are replaced here ({layer_height}, [input_filename_base] ...)\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("o"), "-f", "cli", "--output-filename-format",
                   "[input_filename_base"});
  CHECK(r.err == "error: --output-filename-format: '[input_filename_base' has no closing ']'\n");
  r = run_mlslice({"slice", d.file("in/a.ply"), "-o", d.file("a.cli"), "--output-filename-format", "x.cli"});
  CHECK(r.err == "error: --output-filename-format: names batch outputs (--output-dir -f); -o names the file\n");
  CHECK(!fs::exists(d.file("o")));
}

TEST_CASE("batch names from PrusaSlicer's output_filename_format", "[cli][batch]") {
  TempDir d;
  make_inputs(d);
  const auto r = run_mlslice({"slice", d.file("in/a.ply"), d.file("in/b.ply"), "--output-dir", d.file("out"), "-f",
                              "gcode", "-f", "cli", "--layer-height", "0.3", "--fill-density", "15%",
                              "--output-filename-format", "{input_filename_base}_{layer_height}mm_[fill_density].gcode"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  // The format's extension is each -f format's.
  for (const char* name : {"a_0.3mm_15%.gcode", "a_0.3mm_15%.cli", "b_0.3mm_15%.gcode", "b_0.3mm_15%.cli"})
    CHECK(fs::file_size(d.file(std::string("out/") + name)) > 0);
  const auto s = run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("sla"), "-f", "sl1",
                              "--output-filename-format", "{input_filename_base}_{printer_model}_{exposure_time}s"});
  CAPTURE(s.err);
  REQUIRE(s.status == 0);
  CHECK(fs::file_size(d.file("sla/a_SL1_7.5s.sl1")) > 0);
}

TEST_CASE("a signal while an output is being written removes its temporary and ends the run", "[cli][batch][signal]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  fs::create_directories(d.file("out"));
  for (int sig : {SIGTERM, SIGINT}) {
    CAPTURE(sig);
    // The writer's temporary (io/atomic_file.cpp: .<name>.tmp-<pid>-<n>, n = 0 for the
    // first file of a run) is made a FIFO before mlslice starts, so the write blocks once
    // the pipe is full: the signal comes while the output is half written, every time.
    int ready[2];
    REQUIRE(pipe(ready) == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    const std::string temp_of = d.file("out/.b.cli.tmp-");
    if (pid == 0) {
      close(ready[0]);
      const std::string temp = temp_of + std::to_string(getpid()) + "-0";
      if (mkfifo(temp.c_str(), 0600) != 0) _exit(126);
      if (write(ready[1], "x", 1) != 1) _exit(126);
      close(ready[1]);
      if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(127);
      std::string bin = MLSLICE_BINARY, in = d.file("b.ply"), out = d.file("out/b.cli");
      execl(bin.c_str(), bin.c_str(), "slice", in.c_str(), "-o", out.c_str(), "--layer-height", "0.1", "--threads",
            "1", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(ready[1]);
    char c = 0;
    REQUIRE(read(ready[0], &c, 1) == 1);  // the FIFO exists
    close(ready[0]);
    const std::string temp = temp_of + std::to_string(pid) + "-0";
    const int fifo = open(temp.c_str(), O_RDONLY | O_NONBLOCK);
    REQUIRE(fifo >= 0);
    // Read the first 4 KB of the layer file (the writer has started), then stop reading.
    std::string got;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (got.size() < 4096 && std::chrono::steady_clock::now() < deadline) {
      char buf[4096];
      const ssize_t n = read(fifo, buf, sizeof buf);
      if (n > 0)
        got.append(buf, static_cast<std::size_t>(n));
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    REQUIRE(got.rfind("$$HEADERSTART", 0) == 0);
    REQUIRE(fs::exists(temp));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    close(fifo);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);  // a shell reports 128 + signal: 143, 130
    CHECK(!fs::exists(temp));
    CHECK(!fs::exists(d.file("out/b.cli")));
    CHECK(fs::is_empty(d.file("out")));
  }
}

TEST_CASE("batch folders: --output-dir and the --png-layers P.zip folder are made as mkdir -p would", "[cli][batch]") {
  TempDir d;
  make_inputs(d);
  const auto r = run_mlslice({"slice", d.file("in/a.ply"), d.file("in/b.ply"), "--output-dir", d.file("new/deeper"),
                              "-f", "cli", "--layer-height", "0.5", "--png-layers", d.file("png.zip"), "--jobs", "2"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  for (const char* stem : {"a", "b"}) {
    CHECK(run_mlslice({"inspect", d.file(std::string("new/deeper/") + stem + ".cli")}).status == 0);
    CHECK(slurp(d.file(std::string("png/") + stem + ".zip")).rfind("PK", 0) == 0);
  }
  // A folder P/ gets P/<stem>/ per input, also made.
  REQUIRE(run_mlslice({"slice", d.file("in/a.ply"), "--output-dir", d.file("o2"), "-f", "slc", "--layer-height", "0.5",
                       "--png-layers", d.file("p/q")})
              .status == 0);
  CHECK(fs::exists(d.file("p/q/a/layer_00001.png")));
}

TEST_CASE("threads: --threads 1 keeps every stage on one thread", "[cli][batch][threads]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply"), "--no-normals"}).status == 0);
  // Normals estimated (CGAL, TBB), spacing, noise, open-boundary test, the Morse analysis,
  // slicing, then FDM toolpaths or hatches: the most threads seen at once.
  const std::vector<std::vector<std::string>> runs = {
      {"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--threads", "1"},
      {"slice", d.file("b.ply"), "-o", d.file("b.cli"), "--hatch-spacing", "0.2", "--threads", "1"},
      {"analyze", d.file("b.ply"), "--json", d.file("a.json"), "--threads", "1"},
      {"info", d.file("b.ply"), "--threads", "1"}};
  for (const auto& args : runs) {
    std::size_t most = 0;
    const auto r = run_mlslice_counting_threads(args, most);
    CAPTURE(args[0], args[3], r.err);
    CHECK(r.status == 0);
    CHECK(most == 1);
  }
  // Without --threads the same run uses more than one (the count is not just blind).
  std::size_t most = 0;
  REQUIRE(run_mlslice_counting_threads({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--threads", "2"}, most)
              .status == 0);
  CHECK(most >= 2);
  // A batch of 2 jobs sharing 2 threads: one each.
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "5000", "-o", d.file("s.ply"), "--no-normals"}).status == 0);
  REQUIRE(run_mlslice_counting_threads({"slice", d.file("b.ply"), d.file("s.ply"), "--output-dir", d.file("o"), "-f",
                                        "cli", "--jobs", "2", "--threads", "2"},
                                       most)
              .status == 0);
  CHECK(most <= 2);
}

TEST_CASE("a topology check that fails: exit 3, the message, no layer file", "[cli][batch][strict]") {
  TempDir d;
  // A noisy torus (noise 0.4 mm, spacing 0.62 mm) with h forced to 0.8 mm, far under the
  // 1.85 mm the command line picks for it: the MLS surface is full of noise pits, and the
  // Morse analysis finds extrema that the Reeb graph cannot reconcile with ζ(z).
  REQUIRE(run_mlslice({"sample", "torus-standing", "-n", "5000", "--noise", "0.4", "--seed", "3", "-o",
                       d.file("t.ply")})
              .status == 0);
  auto r = run_mlslice({"analyze", d.file("t.ply"), "--json", d.file("a.json"), "--mls-h", "0.8"});
  CHECK(r.status == 3);
  CHECK(r.err.find("check failed: ") != std::string::npos);
  CHECK(r.err.find("error: " + d.file("t.ply") + ": the topology checks failed (") != std::string::npos);
  r = run_mlslice({"slice", d.file("t.ply"), "-o", d.file("t.cli"), "-o", d.file("t.gcode"), "--mls-h", "0.8",
                   "--strict"});
  CHECK(r.status == 3);
  const std::string last = r.err.substr(r.err.rfind("error: "));
  CHECK(last.find("error: " + d.file("t.ply") + ": ") == 0);
  CHECK(last.find(" analysis check(s) failed (--strict), no layer file written\n") != std::string::npos);
  CHECK(!fs::exists(d.file("t.cli")));
  CHECK(!fs::exists(d.file("t.gcode")));
  // In a batch: the job is "topology" in the summary, the others are written, exit 3.
  fs::create_directories(d.file("in"));
  fs::copy_file(d.file("t.ply"), d.file("in/t.ply"));
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "20000", "-o", d.file("in/s.ply")}).status == 0);  // h 3 x spacing
  r = run_mlslice({"slice", d.file("in/t.ply"), d.file("in/s.ply"), "--output-dir", d.file("out"), "-f", "cli",
                   "--mls-h", "0.8", "--strict", "--report", d.file("rep")});
  CHECK(r.status == 3);
  CHECK(!fs::exists(d.file("out/t.cli")));
  CHECK(fs::exists(d.file("out/s.cli")));
  CHECK(slurp(d.file("rep/summary.json")).find("\"status\": \"topology\"") != std::string::npos);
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
