#!/usr/bin/env bash
# Re-renders the images that README.md and docs/quality.md show: Sponza with GI off / on / indirect alone,
# and the cone-traced indirect light of the test scenes beside the CPU reference (from the accuracy tests'
# HDR output). Review them before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SVOGI_BUILD_DIR:-build}
cmake --build "$build_dir" --target svogi svogi_gpu_tests svogi_suite
show="$build_dir/tests/svogi_suite show"  # linear HDR x exposure, gamma 2.2, side by side, 2x
svogi="$build_dir/svogi"
img=docs/images
"$svogi" render --size 960x540 --gi off --out "$img/sponza-gi-off.png" --log-level warn
"$svogi" render --size 960x540 --out "$img/sponza-gi-on.png" --log-level warn
"$svogi" render --size 960x540 --view indirect-diffuse --out "$img/sponza-indirect.png" --log-level warn

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa-shader-cache" SVOGI_TEST_OUTPUT="$out" \
  "$build_dir/tests/svogi_gpu_tests" --gtest_filter='IndirectAccuracy.Cornell*' >/dev/null
# GPU left, reference right; linear radiance times an exposure, gamma 2.2, each at 2x.
side_by_side() {  # scene exposure
    $show "$img/quality-$1-indirect.png" "$2" "$out/indirect/$1-gpu.hdr" "$out/indirect/$1-reference.hdr"
}
side_by_side cornell-sun 30
side_by_side cornell-emissive 4
scenes=assets/scenes/sealed-room.gltf
"$svogi" render "$scenes" --camera inside --size 128x128 --resolution 128 --view indirect-diffuse \
  --out "$out/inside.hdr" --log-level warn >/dev/null
$show "$img/quality-sealed-room-inside-indirect-x30.png" 30 "$out/inside.hdr"
"$svogi" render "$scenes" --camera outside --size 256x256 --resolution 128 --out "$img/quality-sealed-room-outside.png" \
  --log-level warn >/dev/null
# The quadrant walls (docs/quality.md): tuning room-05 with one wall per cone, without the stop, with the quadrant
# walls (the march's default), the cones marched, then its cached reference and ideal cones image.
"$build_dir/tests/svogi_suite" write "$out/rooms" >/dev/null
room=()
for opts in "--quadrant-walls off" "--stop-at-wall off" ""; do
  # shellcheck disable=SC2086 # each entry is a list of options
  "$svogi" render "$out/rooms/room-05.gltf" --camera front --size 128x128 --resolution 128 --view indirect-diffuse \
    --cone-rays 0 $opts --out "$out/room-05-${#room[@]}.hdr" --log-level warn >/dev/null
  room+=("$out/room-05-${#room[@]}.hdr")
done
$show "$img/quality-room-05-quadrant-walls.png" 2 "${room[@]}" tests/suite/references/room-05-indirect.hdr \
  tests/suite/references/room-05-ideal.hdr
# cornell-moving played by the scene clock (render --frames steps 1/30 s): 0, 0.5, 1.0, 1.5 s, final image
# and indirect light alone.
frames=()
indirect=()
for f in 1 16 31 46; do
  "$svogi" render assets/scenes/cornell-moving.gltf --camera front --size 160x160 --resolution 128 --frames $f \
    --out "$out/moving-$f.hdr" --log-level warn >/dev/null
  "$svogi" render assets/scenes/cornell-moving.gltf --camera front --size 160x160 --resolution 128 --frames $f \
    --view indirect-diffuse --out "$out/moving-indirect-$f.hdr" --log-level warn >/dev/null
  frames+=("$out/moving-$f.hdr")
  indirect+=("$out/moving-indirect-$f.hdr")
done
$show "$img/cornell-moving-frames.png" 1 "${frames[@]}"
$show "$img/cornell-moving-indirect-frames.png" 4 "${indirect[@]}"
# The demo (scripts/demo.sh): Sponza with assets/demo/mover.gltf added, at 3.5, 4.5 and 5.5 s.
for t in 3.5 4.5 5.5; do
  "$svogi" render --add assets/demo/mover.gltf --time $t --eye 7,5,0 --target -3,0,0 --size 480x270 \
    --out "$img/sponza-moving-$t.png" --log-level warn >/dev/null
done
# The rebuild's stages against c312465, from the JSON that scripts/bench-rebuild.sh wrote (docs/performance.md).
python3 scripts/plot-rebuild.py docs/bench/rebuild-2026-12-17-block "$img/rebuild-stages.svg"
git status --short "$img"
