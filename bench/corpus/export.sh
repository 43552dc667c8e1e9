#!/usr/bin/env bash
# Export .scad files to STL one at a time and check each with stlcheck.py.
# usage: bench/corpus/export.sh OUTDIR TIMEOUT file.scad...
# Prints one tab-separated line per file:
#   name  exit  seconds  facets  warnings  stlcheck-line
# and keeps OUTDIR/<name>.stl and OUTDIR/<name>.log (openscad's stderr).
set -u
out=$1; to=$2; shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
for f in "$@"; do
  name=$(basename "$f" .scad)
  rm -f "$out/$name.stl"
  t0=$(date +%s.%N)
  timeout "$to" openscad -o "$out/$name.stl" "$f" >"$out/$name.log" 2>&1
  rc=$?
  t1=$(date +%s.%N)
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}')
  facets=0; check="-"
  if [ -s "$out/$name.stl" ]; then
    facets=$(grep -c 'facet normal' "$out/$name.stl")
    check=$(python3 "$here/stlcheck.py" "$out/$name.stl")
  fi
  warn=$(grep -ciE 'warning|error|not a valid 2-manifold|manifold' "$out/$name.log")
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$rc" "$secs" "$facets" "$warn" "$check"
done
