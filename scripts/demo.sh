#!/usr/bin/env bash
# Quick start (a): set up, build, and run the Sponza GI demo: a glowing cube circles the courtyard, a point
# light orbits above it and a skinned red banner sways (assets/demo/mover.gltf, written by
# scripts/make-demo-mover.py, added with --add), so the octree rebuilt every frame carries their light across
# the floor and the walls. A window when a display
# works, else a headless render to a PNG whose path is printed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir=${SVOGI_BUILD_DIR:-build}
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa-shader-cache"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && "$build_dir/svogi" view --frames 1 --log-level off >/dev/null 2>&1; then
  exec "$build_dir/svogi" view --add assets/demo/mover.gltf "$@"
fi
echo "svogi demo: no usable display, rendering headless instead" >&2
mkdir -p out
exec "$build_dir/svogi" render --add assets/demo/mover.gltf --time 5 --size 1280x720 --out out/sponza.png "$@"
