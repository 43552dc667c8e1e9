#!/usr/bin/env bash
# mlslice's resin archives against PrusaSlicer's (bench/sl1_compare.py): installs PrusaSlicer
# and OpenSCAD if missing, builds mlslice and the corpus tool, runs the comparison.
#   bench/sl1_compare.sh --parts hole_plate,chamfers,lowpoly --printer SL1
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v prusa-slicer >/dev/null || ! command -v openscad >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq prusa-slicer openscad >/dev/null
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMLSLICE_BUILD_BENCH=ON >/dev/null
cmake --build build -j"$(nproc)" --target mlslice mlslice_corpus >/dev/null
exec python3 bench/sl1_compare.py "$@"
