#!/usr/bin/env bash
# Hatching time per layer on a 100-layer job, against the slicing of the same layers
# (the baseline, measured in the same run):
#   bench/hatching.sh [POINTS] [PATTERN]      (default: 100000 lines)
set -euo pipefail
cd "$(dirname "$0")/.."
points=${1:-100000} pattern=${2:-lines}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target mlslice >/dev/null
mkdir -p out
build/bin/mlslice sample box-hole -n "$points" -o "out/hatch-bench-$points.ply"
# The box is 12 mm tall: 0.12 mm layers give 100 planes.
build/bin/mlslice slice "out/hatch-bench-$points.ply" -o "out/hatch-bench.cli" --cli-format binary \
  --layer-height 0.12 --contour-offset 0.05 --contours 1 --hatch-spacing 0.1 --hatch-pattern "$pattern" \
  --report out/hatch-bench.json
python3 - <<'PY'
import json
r = json.load(open("out/hatch-bench.json"))
t = r["timing_s"]
n = len(r["layers"])
print("layers %d: slicing %.2f ms a layer, hatching %.2f ms a layer, ratio hatching / slicing %.2f"
      % (n, 1000 * t["slice"] / n, 1000 * t["hatching"] / n, t["hatching"] / t["slice"]))
PY
