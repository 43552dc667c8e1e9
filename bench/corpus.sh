#!/usr/bin/env bash
# The real-part corpus: installs OpenSCAD if missing, builds mlslice and the corpus tool,
# and runs bench/corpus.py (options passed on: --points N --variants clean,noise2 ...).
#   bench/corpus.sh                                  # every part, clean and 0.2 % noise, 100k points
#   bench/corpus.sh --parts hole_plate,fins --variants clean,noise1,noise2,nonormals
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v openscad >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq openscad >/dev/null
fi
# With --bin DIR the binaries are taken from DIR as they are, and build/ is left alone.
if [[ " $* " != *" --bin "* ]]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMLSLICE_BUILD_BENCH=ON >/dev/null
  cmake --build build -j"$(nproc)" --target mlslice mlslice_corpus >/dev/null
fi
exec python3 bench/corpus.py "$@"
