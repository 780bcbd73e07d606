#!/usr/bin/env bash
# Fuzzing (issue 7, item 5): configures a separate clang build of fuzz/ (libFuzzer + ASan + UBSan),
# writes the seed corpora and runs every fuzz target for N seconds (default 60).
#   scripts/fuzz.sh [seconds]         # e.g. scripts/fuzz.sh 600 for the long runs
# Crashes are written to build/fuzz/artifacts/ and make the script fail; the growing corpora stay
# in build/fuzz/corpus/ (reused by the next run).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
SECONDS_PER_TARGET=${1:-60}
cd "$IGMP_ROOT"
CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/fuzz -j"$JOBS"
build/fuzz/igmp_fuzz_make_seeds build/fuzz/seeds
mkdir -p build/fuzz/artifacts
for target in capability_map_loader:capability_map mesh_pointshell:mesh; do
  name=${target%%:*}
  corpus=${target##*:}
  mkdir -p "build/fuzz/corpus/$corpus"
  echo "== fuzz_$name for ${SECONDS_PER_TARGET} s"
  "build/fuzz/fuzz_$name" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$name-" \
    "build/fuzz/corpus/$corpus" "build/fuzz/seeds/$corpus" 2>&1 | grep -E "^Done|stat::number|ERROR|SUMMARY"
  test "${PIPESTATUS[0]}" -eq 0
done
echo "== fuzzing clean"
