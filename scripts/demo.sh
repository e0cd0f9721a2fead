#!/usr/bin/env bash
# Quick start (a): set up, build, and run the Sponza GI demo. A window when a display works, else a
# headless render to a PNG whose path is printed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir=${SVOGI_BUILD_DIR:-build}
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa-shader-cache"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && "$build_dir/svogi" view --frames 1 --log-level off >/dev/null 2>&1; then
  exec "$build_dir/svogi" view "$@"
fi
echo "svogi demo: no usable display, rendering headless instead" >&2
mkdir -p out
exec "$build_dir/svogi" render --size 1280x720 --out out/sponza.png "$@"
