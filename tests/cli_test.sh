#!/usr/bin/env bash
# The svogi command line: --help everywhere, one-line errors with a non-zero exit, headless output files.
set -u
svogi=$1; root=$2; out=$3
mkdir -p "$out"
fail=0
scene="$root/assets/scenes/cornell-sun.gltf"

expect_error() {  # expect_error "what" "pattern" args...
    local what=$1 pattern=$2; shift 2
    local msg rc
    msg=$("$svogi" "$@" 2>&1 >/dev/null); rc=$?
    local lines; lines=$(printf '%s\n' "$msg" | grep -c .)
    if [ $rc -eq 0 ] || ! grep -q -- "$pattern" <<<"$msg" || [ "$lines" -ne 1 ]; then
        echo "FAIL $what: rc=$rc lines=$lines msg=$msg"; fail=1
    else
        echo "ok   $what: $msg"
    fi
}

for sub in "" render view bench; do
    if ! "$svogi" $sub --help >/dev/null 2>&1; then echo "FAIL --help for '$sub'"; fail=1; fi
done
expect_error "missing scene" "no such file" render "$out/missing.gltf" --out "$out/x.png" --log-level off
expect_error "bad output extension" "must end in .png or .hdr" render "$scene" --out "$out/x.jpg" --log-level off
expect_error "unknown view" "unknown view 'bogus'" render "$scene" --out "$out/x.png" --view bogus --log-level off
expect_error "bad size" "WxH" render "$scene" --out "$out/x.png" --size 12by3 --log-level off
expect_error "unknown camera" "no camera named 'nope'" render "$scene" --out "$out/x.png" --camera nope --log-level off
expect_error "eye without target" "go together" render "$scene" --out "$out/x.png" --eye 1,2,3 --log-level off
expect_error "unknown option" "--bogus" render "$scene" --out "$out/x.png" --bogus
expect_error "bad field of view" "--fov" render "$scene" --out "$out/x.png" --fov -5 --log-level off
expect_error "bad cone count" "--cones" render "$scene" --out "$out/x.png" --cones 40 --log-level off
expect_error "bad aperture" "--aperture" render "$scene" --out "$out/x.png" --aperture 2 --log-level off
expect_error "bad trace resolution" "--trace" render "$scene" --out "$out/x.png" --trace quarter --log-level off
expect_error "bad footprint" "--footprint" render "$scene" --out "$out/x.png" --footprint huge --log-level off
expect_error "bad resolution" "power of two" render "$scene" --out "$out/x.png" --resolution 100 --log-level off
# Sponza at 2048^3 needs more nodes than llvmpipe's 128 MiB storage block holds: refused by the up-front node
# check in seconds, not after a minute of voxelizing (docs/robustness.md); the image is never written. (A GPU
# with larger blocks builds it.)
if "$svogi" render "$scene" --size 8x8 --resolution 32 --gi off --out "$out/probe.png" --log-level info 2>&1 | grep -q "GL: llvmpipe"; then
    expect_error "octree that cannot fit" "nodes at 2048^3" render "$root/assets/sponza/Sponza.gltf" --size 16x9 --resolution 2048 --out "$out/sponza-2048.png" --log-level off
    [ -e "$out/sponza-2048.png" ] && { echo "FAIL the refused render wrote an image"; fail=1; }
fi
printf '{"asset": {"version": "2.0"' >"$out/broken.gltf"
expect_error "malformed glTF" "broken.gltf" render "$out/broken.gltf" --out "$out/x.png" --log-level off
expect_error "eye equals target" "same point" render "$scene" --out "$out/x.png" --eye 1,2,3 --target 1,2,3 --log-level off
expect_error "sun below zero lux" "--sun" render "$scene" --out "$out/x.png" --sun 10,40,-3 --log-level off
expect_error "negative time" "--time" render "$scene" --out "$out/x.png" --time -1 --log-level off
expect_error "unwritable output found first" "cannot write" render "$scene" --out /proc/svogi-nope/x.png --log-level off
expect_error "garbage byte escaped" 'bad\\x01name' render "$out/bad$(printf '\001')name.gltf" --out "$out/x.png" --log-level off
msg=$("$svogi" render "$out/bad$(printf '\001')name.gltf" --out "$out/x.png" 2>&1 >/dev/null)
if printf '%s' "$msg" | LC_ALL=C grep -q "$(printf '\001')"; then echo "FAIL a raw control byte reached the terminal"; fail=1; fi

# Headless renders: PNG and HDR, the path printed on stdout.
p=$("$svogi" render "$scene" --size 64x64 --camera front --out "$out/front.png" --log-level info) || { echo "FAIL render png"; fail=1; }
[ -s "$out/front.png" ] && [ "$p" = "$out/front.png" ] || { echo "FAIL png not written, or stdout is not just its path ($p)"; fail=1; }
q=$("$svogi" render "$scene" --size 16x16 --resolution 32 --quiet --out "$out/quiet.png" --log-level info 2>/dev/null) || { echo "FAIL render --quiet"; fail=1; }
[ -z "$q" ] && [ -s "$out/quiet.png" ] || { echo "FAIL --quiet printed '$q' or wrote nothing"; fail=1; }
ls -a "$out" | grep -q '\.tmp-' && { echo "FAIL a temporary output file was left behind"; fail=1; }
"$svogi" render "$scene" --size 64x64 --view direct-diffuse --out "$out/front.hdr" --log-level warn >/dev/null || { echo "FAIL render hdr"; fail=1; }
head -c 10 "$out/front.hdr" | grep -q '#?RADIANCE' || { echo "FAIL hdr header"; fail=1; }
"$svogi" render "$scene" --size 96x64 --ui --out "$out/ui.png" --log-level warn >/dev/null || { echo "FAIL render --ui"; fail=1; }
"$svogi" render "$scene" --size 64x64 --gi off --resolution 64 --view voxels:4 --out "$out/voxels.png" --log-level warn >/dev/null || { echo "FAIL render voxels"; fail=1; }
# The cone options reach the tracer: one narrow cone sees less of the room than the default six.
"$svogi" render "$scene" --size 32x32 --resolution 64 --view indirect-diffuse --out "$out/cones6.hdr" --log-level warn >/dev/null &&
"$svogi" render "$scene" --size 32x32 --resolution 64 --view indirect-diffuse --cones 1 --aperture 20 --out "$out/cones1.hdr" --log-level warn >/dev/null || { echo "FAIL render --cones"; fail=1; }
cmp -s "$out/cones6.hdr" "$out/cones1.hdr" && { echo "FAIL --cones 1 --aperture 20 rendered the default image"; fail=1; }
"$svogi" render "$scene" --size 32x32 --resolution 64 --view indirect-diffuse --footprint narrow --out "$out/narrow.hdr" --log-level warn >/dev/null || { echo "FAIL render --footprint narrow"; fail=1; }
cmp -s "$out/cones6.hdr" "$out/narrow.hdr" && { echo "FAIL --footprint narrow rendered the default (wide) image"; fail=1; }
"$svogi" bench "$scene" --size 64x64 --frames 2 --warmup 1 --json "$out/bench.json" --log-level warn >/dev/null || { echo "FAIL bench"; fail=1; }
grep -q '"stage_ms"' "$out/bench.json" || { echo "FAIL bench json"; fail=1; }
grep -q '"voxelizer": "compute"' "$out/bench.json" || { echo "FAIL bench json: llvmpipe's auto voxelizer is not compute"; fail=1; }
grep -q '"spilled_leaves": ' "$out/bench.json" || { echo "FAIL bench json: no spilled_leaves"; fail=1; }
grep -q '"leaf_sums"' "$out/bench.json" || { echo "FAIL bench json has no working-set parts"; fail=1; }
! grep -q '"rebuild_dispatch_ms"' "$out/bench.json" || { echo "FAIL bench timed the dispatches unasked"; fail=1; }
"$svogi" bench "$scene" --size 32x32 --frames 1 --warmup 0 --dispatch-times 2 --json "$out/bench-dispatch.json" --log-level warn >/dev/null &&
grep -q '"rebuild_dispatch_ms"' "$out/bench-dispatch.json" && grep -q '"voxel/leaf_accumulate.comp"' "$out/bench-dispatch.json" ||
    { echo "FAIL bench --dispatch-times: no per-program times"; fail=1; }
"$svogi" bench "$scene" --size 32x32 --frames 1 --warmup 0 --voxelizer raster --json "$out/bench-raster.json" --log-level warn >/dev/null || { echo "FAIL bench --voxelizer raster"; fail=1; }
grep -q '"voxelizer": "raster"' "$out/bench-raster.json" || { echo "FAIL --voxelizer raster did not reach the build"; fail=1; }
"$svogi" bench "$scene" --size 64x64 --frames 1 --warmup 0 --trace half --json "$out/bench-half.json" --log-level warn >/dev/null || { echo "FAIL bench --trace half"; fail=1; }
grep -q '"upsample"' "$out/bench-half.json" || { echo "FAIL bench --trace half has no upsample stage"; fail=1; }
# The default trace is adaptive: it traces some of the surface pixels, and --count says how many.
"$svogi" bench "$scene" --size 64x64 --frames 1 --warmup 0 --count --json "$out/bench-adaptive.json" --log-level warn >/dev/null || { echo "FAIL bench --count (adaptive)"; fail=1; }
grep -q '"sampling": "adaptive"' "$out/bench-adaptive.json" && grep -q '"surface_pixels"' "$out/bench-adaptive.json" ||
    { echo "FAIL bench: the default trace is not adaptive, or --count has no surface pixels"; fail=1; }
# The scene clock: render --frames steps an animated scene 1/30 s per frame; bench --animate times posing it.
moving="$root/assets/scenes/cornell-moving.gltf"
"$svogi" render "$moving" --size 32x32 --resolution 32 --time 0.5 --view direct-diffuse --out "$out/moving1.hdr" --log-level warn >/dev/null &&
"$svogi" render "$moving" --size 32x32 --resolution 32 --time 0.5 --frames 4 --view direct-diffuse --out "$out/moving4.hdr" --log-level warn >/dev/null || { echo "FAIL render an animated scene"; fail=1; }
cmp -s "$out/moving1.hdr" "$out/moving4.hdr" && { echo "FAIL --frames 4 did not move the animated scene"; fail=1; }
"$svogi" bench "$moving" --size 32x32 --resolution 32 --frames 2 --warmup 1 --animate --json "$out/bench-animate.json" --log-level warn >/dev/null || { echo "FAIL bench --animate"; fail=1; }
grep -q '"animated": true' "$out/bench-animate.json" && grep -q '"animate"' "$out/bench-animate.json" || { echo "FAIL bench --animate JSON has no animate stage"; fail=1; }
# Posed on the GPU (--pose gpu; auto is cpu on llvmpipe): the same frames as posed on the CPU, and a `pose` stage.
"$svogi" render "$moving" --size 32x32 --resolution 32 --time 0.5 --frames 4 --pose gpu --view direct-diffuse --out "$out/moving4-gpu.hdr" --log-level warn >/dev/null || { echo "FAIL render --pose gpu"; fail=1; }
cmp -s "$out/moving1.hdr" "$out/moving4-gpu.hdr" && { echo "FAIL --pose gpu did not move the animated scene"; fail=1; }
"$svogi" bench "$moving" --size 32x32 --resolution 32 --frames 2 --warmup 1 --animate --pose gpu --json "$out/bench-pose.json" --log-level warn >/dev/null &&
grep -q '"pose"' "$out/bench-pose.json" || { echo "FAIL bench --animate --pose gpu has no pose stage"; fail=1; }
# Several files in one scene: --add FILE@X,Y,Z[,SCALE].
"$svogi" render "$scene" --add "$moving@0.2,0,0,0.5" --size 32x32 --resolution 32 --out "$out/added.png" --log-level warn >/dev/null || { echo "FAIL render --add"; fail=1; }
expect_error "--add a missing file" "nope.gltf" render "$scene" --add "$out/nope.gltf" --out "$out/x.png" --log-level warn
expect_error "--add a bad placement" "is not X,Y,Z" render "$scene" --add "$moving@1,2" --out "$out/x.png"
expect_error "--add a bad scale" "scale is not a finite number > 0" render "$scene" --add "$moving@1,2,3,-1" --out "$out/x.png"
# --probe X,Y prints one pixel's cones: a row per diffuse cone and one for the specular cone.
probe=$("$svogi" render "$scene" --size 32x32 --resolution 32 --probe 16,28 --out "$out/probe.png" --log-level warn --quiet) ||
    { echo "FAIL render --probe"; fail=1; }
rows=$(grep -cE '^([0-9]+|spec) ' <<<"$probe")
if [ "$rows" -ne 13 ] || ! grep -q '^pixel 16,28: indirect diffuse' <<<"$probe"; then
    echo "FAIL render --probe: $rows cone rows in: $probe"; fail=1
else
    echo "ok   render --probe: $rows cone rows"
fi
ideal=$("$svogi" render "$scene" --size 32x32 --resolution 32 --probe 16,28 --probe-ideal 64 --out "$out/probe.png" --log-level warn --quiet) ||
    { echo "FAIL render --probe-ideal"; fail=1; }
if [ "$(grep -cE '^[0-9]+ ' <<<"$ideal")" -ne 24 ] || ! grep -q '^ideal indirect diffuse' <<<"$ideal"; then
    echo "FAIL render --probe-ideal: $ideal"; fail=1
else
    echo "ok   render --probe-ideal: the cones beside the ideal ones"
fi
# --probe-steps N prints cone N's march, a row per step (the diffuse cones marched: --cone-rays 0).
steps=$("$svogi" render "$scene" --size 32x32 --resolution 32 --cone-rays 0 --probe 16,28 --probe-steps 5 --out "$out/probe.png" --log-level warn --quiet) ||
    { echo "FAIL render --probe-steps"; fail=1; }
if ! grep -q '^cone 5, step by step' <<<"$steps" || ! grep -q '^walls at (per quadrant)' <<<"$steps"; then
    echo "FAIL render --probe-steps: $steps"; fail=1
else
    echo "ok   render --probe-steps: cone 5's march"
fi
expect_error "--probe-steps of a cone cast as rays" "the diffuse cones are cast as rays, not marched" render "$scene" --size 32x32 --probe 16,28 --probe-steps 5 --out "$out/x.png" --log-level warn
expect_error "--cone-rays past its range" "'33' is not 0..32" render "$scene" --size 32x32 --cone-rays 33 --out "$out/x.png" --log-level warn
expect_error "--probe-steps without --probe" "goes with --probe" render "$scene" --size 32x32 --probe-steps 1 --out "$out/x.png" --log-level warn
expect_error "--cone-ring with GI off" "needs GI on" render "$scene" --size 32x32 --gi off --cone-ring 1 --out "$out/x.png" --log-level warn
expect_error "--cone-ring past the set's rings" "a set of 6 cones has rings 0..1" render "$scene" --size 32x32 --cones 6 --cone-ring 2 --out "$out/x.png" --log-level warn
expect_error "--probe-steps past the cones" "the cones are 0..11 and 12 (the specular one)" render "$scene" --size 32x32 --probe 16,28 --probe-steps 13 --out "$out/x.png" --log-level warn
expect_error "--probe-ideal without --probe" "goes with --probe" render "$scene" --size 32x32 --probe-ideal 16 --out "$out/x.png" --log-level warn
expect_error "--probe-ideal on a moving scene" "the scene as loaded" render "$moving" --size 32x32 --probe 1,1 --probe-ideal 16 --frames 2 --out "$out/x.png" --log-level warn
expect_error "--probe not a pixel" "is not X,Y" render "$scene" --size 32x32 --probe 16x28 --out "$out/x.png" --log-level warn
expect_error "--probe outside" "lies outside the 32x32 image" render "$scene" --size 32x32 --probe 16,32 --out "$out/x.png" --log-level warn
expect_error "--probe at half resolution" "needs the full-resolution trace" render "$scene" --size 32x32 --probe 1,1 --trace half --out "$out/x.png" --log-level warn
expect_error "--probe with the adaptive trace" "needs the full-resolution trace" render "$scene" --size 32x32 --probe 1,1 --trace adaptive --out "$out/x.png" --log-level warn
[ $fail -eq 0 ] && echo "cli: all passed"
exit $fail
