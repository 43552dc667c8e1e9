#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest over the Catch2 suites).
source "$(dirname "$0")/common.sh"
install_packages
build
cd build
ctest --output-on-failure -j"$(nproc)"
