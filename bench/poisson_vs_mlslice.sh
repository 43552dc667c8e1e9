#!/usr/bin/env bash
# Builds the Poisson benchmark and runs it on a 100k-point scan with 100 layers:
#   bench/poisson_vs_mlslice.sh [SHAPE] [POINTS] [LAYERS]      (default: trefoil 100000 100)
set -euo pipefail
cd "$(dirname "$0")/.."
shape=${1:-trefoil} points=${2:-100000} layers=${3:-100}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMLSLICE_BUILD_BENCH=ON >/dev/null
cmake --build build -j"$(nproc)" --target mlslice mlslice_bench_poisson
mkdir -p out
build/bin/mlslice sample "$shape" -n "$points" -o "out/bench-$shape-$points.ply"
build/bin/mlslice_bench_poisson "out/bench-$shape-$points.ply" --layers "$layers"
