#!/usr/bin/env bash
# How the cost of `mlslice slice` grows with points (10k -> 1M, 100 layers) and with
# layers (10 -> 1000, 100k points), on the trefoil-tube fixture (26 mm tall).
#   bench/scaling.sh [SHAPE]
set -euo pipefail
cd "$(dirname "$0")/.."
B=${MLSLICE:-build/bin/mlslice}
shape=${1:-trefoil}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
height=$($B sample --list | awk -v s="$shape" '$1 == s { print $9 }')
run() {  # points layers
  $B sample "$shape" -n "$1" -o "$tmp/c.ply"
  local lh
  lh=$(python3 -c "print($height / $2)")
  $B slice "$tmp/c.ply" -o "$tmp/c.cli" --layer-height "$lh" --report "$tmp/r.json" >/dev/null
  python3 - "$tmp/r.json" "$1" "$2" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); t = r["timing_s"]
surface = sum(t.get(k, 0) for k in ("read", "validate", "normals", "spacing", "index", "noise"))
morse = sum(t.get(k, 0) for k in ("candidates", "refine", "entities", "integral_lines", "reeb"))
print(f"{int(sys.argv[2]):>8} points {len(r['layers']):>5} layers: surface {surface:7.3f} s, Morse {morse:7.3f} s, "
      f"slice {t['slice']:7.3f} s, total {t['total']:7.3f} s, mismatched layers {r['mismatched_layers']}")
PY
}
echo "points (100 layers):"
for n in 10000 100000 1000000; do run "$n" 100; done
echo "layers (100k points):"
for l in 10 100 1000; do run 100000 "$l"; done
