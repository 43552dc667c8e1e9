#!/usr/bin/env bash
# Measures which h keeps the true topology of the analytic fixtures under noise:
# for each shape and noise level (a fraction of the model's largest extent), samples
# N points, runs `mlslice analyze` with h = F x average spacing for each factor F (or the
# automatic h for F = auto), and prints ok (every check holds, genus right) or FAIL.
#
#   bench/topology_sweep.sh [-n POINTS] [-s SEED] [-f "auto 2 3"] [-z "0 0.0025 0.005 0.01"]
#
# Needs build/bin/mlslice (./scripts/demo.sh builds it) and python3 (for the JSON).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${MLSLICE:-build/bin/mlslice}  # the binary (MLSLICE=... to use a copy while rebuilding)
n=20000 seed=7 factors="auto 2 3" levels="0 0.0025 0.005 0.01"
while getopts "n:s:f:z:" opt; do
  case $opt in
    n) n=$OPTARG ;; s) seed=$OPTARG ;; f) factors=$OPTARG ;; z) levels=$OPTARG ;;
    *) exit 1 ;;
  esac
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
genus_of() { case $1 in sphere|box|monkey-saddle) echo 0 ;; double-torus) echo 2 ;; *) echo 1 ;; esac; }
printf "%-15s %-7s" shape noise
for f in $factors; do printf " %-16s" "h=$f"; done
echo
for shape in sphere torus-flat torus-standing torus-tilted double-torus trefoil box box-hole monkey-saddle; do
  size=$($B sample --list | awk -v s="$shape" '$1 == s { m = $5; if ($7 > m) m = $7; if ($9 > m) m = $9; print m }')
  for z in $levels; do
    sigma=$(python3 -c "print($z * $size)")
    $B sample "$shape" -n "$n" --noise "$sigma" --seed "$seed" -o "$tmp/c.ply"
    spacing=$($B info "$tmp/c.ply" --json --probe 1 | python3 -c "import json,sys; print(json.load(sys.stdin)['average_spacing'])")
    printf "%-15s %-7s" "$shape" "$(python3 -c "print(f'{$z*100:.2f}%')")"
    for f in $factors; do
      args=()
      [ "$f" != auto ] && args=(--mls-h "$(python3 -c "print($f * $spacing)")")
      start=$(date +%s.%N)
      if out=$(timeout 600 $B analyze "$tmp/c.ply" --json "$tmp/a.json" "${args[@]}" 2>/dev/null) &&
         [ "$(echo "$out" | grep -o 'genus [0-9-]*' | cut -d' ' -f2)" = "$(genus_of "$shape")" ]; then
        r=ok
      else
        r=FAIL
      fi
      printf " %-4s %6.1fs     " "$r" "$(python3 -c "print($(date +%s.%N) - $start)")"
    done
    echo
  done
done
