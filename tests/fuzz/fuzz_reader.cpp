// libFuzzer target for one reader, chosen at compile time (MLSLICE_FUZZ_FORMAT): the input
// bytes are written to a file of that extension and read as a user's file would be. Bad
// input must end in InputError; anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/input_error.hpp"
#include "io/read_layers.hpp"
#include "io/read_point_cloud.hpp"

namespace {

const std::string& path() {
  static const std::string p = "/tmp/mlslice-fuzz-" + std::to_string(::getpid()) + "." MLSLICE_FUZZ_FORMAT;
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const std::string format = MLSLICE_FUZZ_FORMAT;
  try {
    if (format == "cli" || format == "slc")
      (void)mlslice::read_layer_file(path());
    else
      (void)mlslice::read_point_cloud(path());
  } catch (const mlslice::InputError&) {
    // the expected outcome for bad bytes
  }
  return 0;
}
