#!/usr/bin/env bash
# Builds the libFuzzer targets of the readers (PLY, XYZ, CLI, SLC) with clang, address and
# undefined-behaviour sanitizers in build-fuzz/, and runs each for SECONDS (default 60) from
# the seeds in tests/fuzz/seeds/ plus the bundled examples and the bad-input corpus.
# Fails on any finding (crash, sanitizer report, unexpected exception, timeout, leak);
# prints executions, coverage and findings per target.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMLSLICE_BUILD_FUZZ=ON \
  -DMLSLICE_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_ply fuzz_xyz fuzz_cli fuzz_slc >/dev/null
# A fresh corpus from the seeds and a fixed libFuzzer seed, so that a run here explores as
# CI's does (time-bounded runs still differ in how far they get).
rm -rf build-fuzz/corpus
mkdir -p build-fuzz/corpus
status=0 passed=0 failed=0
for format in ply xyz cli slc; do
  corpus=build-fuzz/corpus/$format
  mkdir -p "$corpus"
  cp tests/fuzz/seeds/$format/* "$corpus"/ 2>/dev/null || true
  case $format in
    ply) cp examples/*.ply tests/data/bad/*.ply "$corpus"/ ;;
    xyz) cp tests/data/bad/*.xyz "$corpus"/ ;;
  esac
  log=build-fuzz/fuzz-$format.log
  if build-fuzz/bin/fuzz_$format "$corpus" -max_total_time="$seconds" -seed=1 -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix=build-fuzz/finding-$format- >"$log" 2>&1; then
    result=ok
    passed=$((passed + 1))
  else
    result=FINDING
    status=1
    failed=$((failed + 1))
  fi
  execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}' || true)
  cov=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -o 'cov: [0-9]*' | awk '{print $2}' || true)
  echo "fuzz $format: $result, ${execs:-?} executions in ${seconds} s, coverage ${cov:-?} edges, corpus $(ls "$corpus" | wc -l) files"
  if [ "$result" != ok ]; then tail -40 "$log"; fi
done
echo "fuzz: $passed passed, $failed failed"
exit $status
