#!/usr/bin/env bash
# The main job: install what is missing, build Release, run the demo on the default scene.
# Extra arguments go to the demo program (see `build/release/examples/plan_grasp --help`).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
igmp_install_packages
cmake -S "$IGMP_ROOT" -B "$IGMP_ROOT/build/release" -DCMAKE_BUILD_TYPE=Release \
  -DIGMP_BUILD_TESTS=OFF -DIGMP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$IGMP_ROOT/build/release" -j"$JOBS" --target plan_grasp
cd "$IGMP_ROOT"
"$IGMP_ROOT/build/release/examples/plan_grasp" "$@"
