#!/usr/bin/env bash
# Side by side with PrusaSlicer on the same model and settings: PrusaSlicer slices the exact
# mesh (mlslice sample --mesh), mlslice a point sample of it.
#   bench/prusaslicer_compare.sh [SHAPE] [POINTS] [MLSLICE OPTION ...]   (default: box-hole 100000)
# Options after POINTS go to mlslice only (e.g. --overhangs 0 for the figures before them).
# Installs Debian's prusa-slicer if it is missing (as root). Prints layers, filament and the
# time each took, and writes out/compare-<shape>.{stl,ply,prusa.gcode,mlslice.gcode}.
set -euo pipefail
cd "$(dirname "$0")/.."
shape=${1:-box-hole} points=${2:-100000}
shift $(($# < 2 ? $# : 2))
if ! command -v prusa-slicer >/dev/null; then
  [ "$(id -u)" -eq 0 ] || { echo "needs prusa-slicer: sudo apt-get install -y prusa-slicer" >&2; exit 1; }
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq prusa-slicer >/dev/null
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target mlslice >/dev/null
mkdir -p out
base=out/compare-$shape
build/bin/mlslice sample "$shape" -n "$points" -o "$base.ply" --mesh "$base.stl"
# The same settings for both (PrusaSlicer's names; widths 0.45 mm everywhere).
settings=(--layer-height 0.3 --first-layer-height 0.25 --perimeters 2 --fill-density 15%
          --fill-pattern rectilinear --fill-angle 45 --top-solid-layers 3 --bottom-solid-layers 3
          --skirts 1 --skirt-distance 6 --nozzle-diameter 0.4 --filament-diameter 1.75
          --extrusion-multiplier 1 --temperature 210 --bed-temperature 60 --center 100,100
          --gcode-flavor marlin --travel-speed 130 --perimeter-speed 45 --external-perimeter-speed 25
          --infill-speed 80 --solid-infill-speed 20 --top-solid-infill-speed 15 --first-layer-speed 30
          --retract-length 0.8 --retract-speed 35 --retract-before-travel 2
          --cooling --slowdown-below-layer-time 5 --min-print-speed 10)
prusa_width=(--extrusion-width 0.45 --first-layer-extrusion-width 0.45 --perimeter-extrusion-width 0.45
             --external-perimeter-extrusion-width 0.45 --infill-extrusion-width 0.45
             --solid-infill-extrusion-width 0.45 --top-infill-extrusion-width 0.45)
now() { date +%s.%N; }
t0=$(now)
prusa-slicer --export-gcode "$base.stl" --output "$base.prusa.gcode" "${settings[@]}" "${prusa_width[@]}" \
  >/dev/null 2>&1
t1=$(now)
build/bin/mlslice slice "$base.ply" -o "$base.mlslice.gcode" "${settings[@]}" --extrusion-width 0.45 "$@" 2>/dev/null
t2=$(now)
report() {  # file name time
  local layers filament estimate
  layers=$(grep -c '^;LAYER_CHANGE' "$1")
  filament=$(grep '^; filament used \[mm\]' "$1" | head -1 | sed 's/.*= //')
  estimate=$(grep '^; estimated printing time (normal mode)' "$1" | head -1 | sed 's/.*= //')
  printf '%-12s layers %4d  filament %9.2f mm  estimated print %-10s slicing %6.2f s\n' "$2" "$layers" \
    "$filament" "$estimate" "$3"
}
report "$base.prusa.gcode" PrusaSlicer "$(awk "BEGIN {print $t1 - $t0}")"
report "$base.mlslice.gcode" mlslice "$(awk "BEGIN {print $t2 - $t1}")"
fp=$(grep '^; filament used \[mm\]' "$base.prusa.gcode" | head -1 | sed 's/.*= //')
fm=$(grep '^; filament used \[mm\]' "$base.mlslice.gcode" | head -1 | sed 's/.*= //')
echo "filament mlslice / PrusaSlicer: $(awk "BEGIN {printf \"%.4f\", $fm / $fp}")"
