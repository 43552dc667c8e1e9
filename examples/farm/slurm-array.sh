#!/usr/bin/env bash
# The same job as a Slurm array: one task per scan, each on its own node or core set.
#   ls scans/*.ply > scans.txt
#   sbatch --array=1-$(wc -l < scans.txt) examples/farm/slurm-array.sh scans.txt out/
#SBATCH --job-name=mlslice
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=00:30:00
set -euo pipefail
list=$1 out=$2
scan=$(sed -n "${SLURM_ARRAY_TASK_ID}p" "$list")
mkdir -p "$out/reports"
# Exit status 1 (bad scan), 2 (internal error) or 3 (--strict topology) marks the task failed
# in sacct; outputs appear complete or not at all (written to a temporary, then renamed).
exec mlslice slice "$scan" --output-dir "$out" -f gcode -f cli --report "$out/reports/$(basename "${scan%.*}")" \
  --threads "${SLURM_CPUS_PER_TASK:-2}" --progress json --strict
