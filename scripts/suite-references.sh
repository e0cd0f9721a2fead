#!/usr/bin/env bash
# Rebuilds the cached CPU references of the generated room suite (tests/suite/references/): the
# indirect-diffuse reference and the ideal cone tracer's image of each room, and manifest.json with each
# room's file hash, sample count and the measured difference between two references of different seeds.
# Rooms whose cached hash and estimator match are kept; delete a room's entry to force it. Run after changing
# tests/support/RoomSuite.cpp or the CPU reference (engine/cpu/RayTracer.cpp). About 30 minutes here.
#   bash scripts/suite-references.sh [FIRST LAST]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SVOGI_BUILD_DIR:-build}
cmake --build "$build_dir" --target svogi_suite
"$build_dir/tests/svogi_suite" references "$@"
