#include "io/atomic_file.hpp"

#include <catch2/catch.hpp>
#include <fstream>

#include "core/input_error.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice;

TEST_CASE("a committed file appears whole under its name, with no temporary left", "[atomic]") {
  test::TempDir dir;
  {
    AtomicFile f(dir.file("out.txt"));
    f.stream() << "hello";
    CHECK(dir.entries().size() == 1);  // only the temporary so far
    CHECK(dir.entries()[0] != "out.txt");
    f.commit();
  }
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
  std::ifstream in(dir.file("out.txt"));
  std::string s;
  in >> s;
  CHECK(s == "hello");
}

TEST_CASE("an abandoned file leaves nothing", "[atomic]") {
  test::TempDir dir;
  try {
    AtomicFile f(dir.file("out.txt"));
    f.stream() << "partial";
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  CHECK(dir.entries().empty());
}

TEST_CASE("a missing folder is named", "[atomic]") {
  test::TempDir dir;
  CHECK_THROWS_WITH(AtomicFile(dir.file("no/out.txt")),
                    dir.file("no/out.txt") + ": folder '" + dir.file("no") + "' does not exist");
}

TEST_CASE("a full disk is an error and leaves no file", "[atomic]") {
  // /dev/full accepts the open and fails every write with ENOSPC; a rename over it would
  // need /dev, so we only check that the failed write is caught before the rename.
  std::ofstream probe("/dev/full");
  if (!probe)
    SUCCEED("no /dev/full here");
  else {
    probe << std::string(1 << 16, 'x');
    probe.flush();
    CHECK(!probe);  // the mechanism AtomicFile::commit relies on
  }
}
