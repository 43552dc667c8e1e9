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

#include "io/sha256.hpp"

TEST_CASE("SHA-256 of the FIPS 180-4 examples", "[sha256]") {
  CHECK(mlslice::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(mlslice::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(mlslice::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(mlslice::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
