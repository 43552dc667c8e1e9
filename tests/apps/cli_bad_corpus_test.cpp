// The bad-input corpus (tests/data/bad/), tried as a new user would: through the command
// line, each must give exit 1, one line `error: <file>: <what>`, no output file, and
// finish within a few seconds. Also a directory as input, an unwritable output folder and
// a full disk.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice::test;
namespace fs = std::filesystem;

namespace {
const std::string kBad = MLSLICE_TESTS_DIR "/data/bad/";
}

TEST_CASE("every file of the bad-input corpus is one clear error, fast, with no output", "[cli][bad][corpus]") {
  const std::vector<std::pair<std::string, std::string>> corpus = {
      {"empty.ply", ": file is empty, expected a point cloud"},
      {"truncated.ply", ": the header promises 200 vertices (12 bytes each), the file holds 150"},
      {"garbage.ply", ": point 1 of 50: x = -nan, expected a finite number"},
      {"huge-count.ply", ": the header promises 1099511627776 vertices (12 bytes each), the file holds 100"},
      {"nan.xyz", ":18: y = nan, expected a finite number"},
      {"inf.xyz", ":4: x = inf, expected a finite number"},
      {"huge-coordinates.xyz", ": point 10 of 200: z = 1e+300, expected |coordinate| <= 1e+09 mm"},
      {"duplicates.xyz", ": all 100 points coincide, expected a surface"},
      {"three-points.xyz", ": 3 points, expected at least 16 for a surface"},
      {"plane.xyz", ": all points lie on a plane, expected a closed surface"},
      {"zero-normals.xyz",
       ": point 13 of 200: normal has zero length, expected a unit vector (use --normals estimate to recompute them)"},
      {"columns-swapped.xyz",
       ": point 1 of 200: normal has length 9.99999317, expected a unit vector (columns in the order x y z nx ny nz?)"},
      {"text-in-numbers.xyz", ":6: 'two' is not a number, expected 3 or 6 numbers"},
  };
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kBad)) files += e.is_regular_file();
  CHECK(files == corpus.size());  // every file of the corpus is in the table
  for (const auto& [name, what] : corpus) {
    CAPTURE(name);
    TempDir d;
    const auto start = std::chrono::steady_clock::now();
    const auto r = run_mlslice({"slice", kBad + name, "-o", d.file("out.cli"), "-o", d.file("out.gcode")});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(r.status == 1);
    CHECK(r.err == "error: " + kBad + name + what + "\n");  // file:line for text records
    CHECK(d.entries().empty());
    CHECK(seconds < 5.0);
  }
}

TEST_CASE("a directory as input, an unwritable folder, a full disk", "[cli][bad][corpus]") {
  TempDir d;
  auto r = run_mlslice({"slice", d.path(), "-o", d.file("o.cli")});
  CHECK(r.status == 1);
  CHECK(r.err == "error: " + d.path() + ": is a directory, expected a point-cloud file\n");
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "6000", "-o", d.file("b.ply")}).status == 0);
  // /proc/self cannot take a file, even for root (CI runs as root, so permissions would not do).
  r = run_mlslice({"slice", d.file("b.ply"), "-o", "/proc/self/o.cli", "--layer-height", "1"});
  CHECK(r.status == 1);
  CHECK(r.err.rfind("error: /proc/self/o.cli: cannot write in '/proc/self': ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  // A full disk: the child may write at most 64 KiB (RLIMIT_FSIZE, SIGXFSZ ignored so that
  // the write fails with EFBIG as on a full disk).
  fs::create_directories(d.file("full"));
  const std::string out = d.file("full/o.cli"), err_path = d.file("err.txt");
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    if (!freopen("/dev/null", "w", stdout) || !freopen(err_path.c_str(), "w", stderr)) _exit(127);
    rlimit lim{64 * 1024, 64 * 1024};
    setrlimit(RLIMIT_FSIZE, &lim);
    const std::string bin = MLSLICE_BINARY, in = d.file("b.ply");
    execl(bin.c_str(), bin.c_str(), "slice", in.c_str(), "-o", out.c_str(), "--layer-height", "0.1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  std::ifstream e(err_path);
  std::string message((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  CHECK(message == "error: " + out + ": write failed (disk full?), no file written\n");
  CHECK(fs::is_empty(d.file("full")));
}
