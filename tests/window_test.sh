#!/usr/bin/env bash
# `svogi view` in a real GLFW window under Xvfb: a few frames with the ImGui panel, then a screenshot.
set -u
svogi=$1; root=$2; out=$3
mkdir -p "$out"
rm -f "$out/window.png"
xvfb-run -a -s "-screen 0 800x600x24" "$svogi" view "$root/assets/scenes/cornell-sun.gltf" --size 320x240 \
    --frames 3 --screenshot "$out/window.png" --log-level info >"$out/window.log" 2>&1 ||
    { echo "FAIL svogi view exited with $?"; cat "$out/window.log"; exit 1; }
[ -s "$out/window.png" ] || { echo "FAIL no screenshot"; exit 1; }
# Xvfb's GL is llvmpipe: the window takes the software preset (half-resolution trace, 128^3, narrow
# footprint, 4 cones, the trace spread over 4 frames, the cones marched) unless told otherwise, and says so.
for choice in "half-resolution trace" "128^3 octree" "narrow footprint" "4 cones" "spread over 4 frames" \
    "cones marched"; do
    grep -q "software renderer:.*$choice" "$out/window.log" ||
        { echo "FAIL view did not pick the $choice"; cat "$out/window.log"; exit 1; }
done
# An animated scene plays in the window (the clock advances every frame, the panel has its controls).
xvfb-run -a -s "-screen 0 800x600x24" "$svogi" view "$root/assets/scenes/cornell-moving.gltf" --size 320x240 \
    --resolution 32 --frames 3 --screenshot "$out/window-moving.png" --log-level info >"$out/window-moving.log" 2>&1 ||
    { echo "FAIL svogi view of an animated scene exited with $?"; cat "$out/window-moving.log"; exit 1; }
[ -s "$out/window-moving.png" ] || { echo "FAIL no screenshot of the animated scene"; exit 1; }
echo "window: ok ($out/window.png, $out/window-moving.png)"
