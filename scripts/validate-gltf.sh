#!/usr/bin/env bash
# Every glTF the project writes or ships, through the Khronos glTF-Validator: assets/scenes, the demo object
# (assets/demo, written by scripts/make-demo-mover.py), the generated room
# suite, the small-emitter scenes (scripts/small-emitter.py) (and the rooms the tests write, such as a room whose faces are cut finer), Sponza; 0 errors expected. The validator is the npm package gltf-validator (Debian's nodejs and npm),
# installed on first use into build/tools (a developer tool: the build itself downloads nothing). With
# --optional (scripts/test.sh), a machine that cannot install it says so and the check is skipped.
#   bash scripts/validate-gltf.sh [BUILD_DIR] [--optional]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-${SVOGI_BUILD_DIR:-build}}
optional=${2:-}
tools="$build_dir/tools"
if [ ! -f "$tools/node_modules/gltf-validator/index.js" ]; then
    if ! command -v npm >/dev/null || ! command -v node >/dev/null ||
        ! npm install --prefix "$tools" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10 >/dev/null 2>&1; then
        echo "validate-gltf: cannot install the npm package gltf-validator (needs node, npm and the network)" >&2
        [ "$optional" = --optional ] && { echo "validate-gltf: skipped" >&2; exit 0; }
        exit 1
    fi
fi
rooms=$(mktemp -d)
trap 'rm -rf "$rooms"' EXIT
"$build_dir/tests/svogi_suite" write "$rooms" >/dev/null
python3 scripts/small-emitter.py --write "$rooms/small-emitter"
# The demo object is written by a script: check that it is what the script writes, then validate it.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    python3 scripts/make-demo-mover.py >/dev/null
    git diff --quiet -- assets/demo/mover.gltf ||
        { echo "validate-gltf: assets/demo/mover.gltf differs from what scripts/make-demo-mover.py writes" >&2; exit 1; }
fi
# The scenes the tests write, when the tests have run: the well-formed ones of the import tests (the rest of
# that folder, and cli/, are broken on purpose), and every file of the folders that hold only well-formed ones.
written=()
for f in skinned morph clock; do
    if [ -f "$build_dir/test-output/import/$f.gltf" ]; then written+=("$build_dir/test-output/import/$f.gltf"); fi
done
for d in alpha-mask animation limits octree punctual raytracer shaders suite-rooms; do
    for f in "$build_dir/test-output/$d"/*.gltf; do [ -f "$f" ] && written+=("$f"); done
done
node scripts/validate-gltf.mjs "$tools/node_modules" assets/scenes/*.gltf assets/demo/*.gltf assets/sponza/Sponza.gltf "$rooms"/*.gltf "$rooms"/small-emitter/*.gltf "${written[@]}"
