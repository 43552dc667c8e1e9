#!/usr/bin/env bash
# A print farm's loop: every scan in a folder sliced to G-code and CLI, N at a time, with
# GNU parallel (Debian package `parallel`) or, without it, xargs -P. One JSON report per
# scan and a line per failure; the exit status says whether any scan failed.
#   examples/farm/slice-folder.sh SCANS/ OUT/ [JOBS] [-- extra mlslice options]
set -euo pipefail
scans=$1 out=$2 jobs=${3:-2}
shift $(( $# >= 3 ? 3 : $# ))
[ "${1:-}" = "--" ] && shift
mlslice=${MLSLICE:-mlslice}
export MLSLICE_BIN=$mlslice OUT=$out MLSLICE_EXTRA="$*"  # extra options: split on spaces
mkdir -p "$out/reports"
if command -v parallel >/dev/null; then
  # One mlslice process per scan; --halt never: keep going past a bad scan.
  find "$scans" -maxdepth 1 -type f \( -name '*.ply' -o -name '*.xyz' \) -print0 |
    parallel -0 -j "$jobs" --halt never \
      "$mlslice" slice {} --output-dir "$out" -f gcode -f cli --report "$out/reports/{/.}" --threads 1 \
      --progress none "$@"
else
  # xargs exits 123 when any scan failed.
  find "$scans" -maxdepth 1 -type f \( -name '*.ply' -o -name '*.xyz' \) -print0 |
    xargs -0 -P "$jobs" -n 1 sh -c 'scan=$1; stem=$(basename "${scan%.*}")
      exec "$MLSLICE_BIN" slice "$scan" --output-dir "$OUT" -f gcode -f cli --report "$OUT/reports/$stem" \
        --threads 1 --progress none $MLSLICE_EXTRA' sh-slice
fi
# Or one process for the whole folder (the same bytes, one summary.json):
#   mlslice slice "$scans"/*.ply --output-dir "$out" -f gcode -f cli --jobs "$jobs" --report "$out/reports"
