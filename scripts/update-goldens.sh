#!/usr/bin/env bash
# Rewrites tests/goldens/*.png from the current renderer (review the images before committing them).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SVOGI_BUILD_DIR:-build}
cmake --build "$build_dir" --target svogi_gpu_tests
MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa-shader-cache" SVOGI_UPDATE_GOLDENS=1 \
  "$build_dir/tests/svogi_gpu_tests" --gtest_filter='*Golden*:*Sponza*' "$@"
git status --short tests/goldens
