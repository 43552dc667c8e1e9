#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: ctest over the Catch2 suites, then
# the readers' libFuzzer targets for MLSLICE_FUZZ_SECONDS each (default 60; 0 skips them).
source "$(dirname "$0")/common.sh"
install_packages
build
(cd build && ctest --output-on-failure -j"$(nproc)")
fuzz_seconds=${MLSLICE_FUZZ_SECONDS:-60}
if [ "$fuzz_seconds" -gt 0 ]; then
  ./scripts/fuzz.sh "$fuzz_seconds"
fi
