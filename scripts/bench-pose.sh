#!/usr/bin/env bash
# What posing an animation costs, on the CPU (scene::poseScene + upload) and on the GPU (shaders/scene/pose.comp):
# a generated skinned grid of N x N vertices (scripts/make-skinned-grid.py), `svogi bench --animate` with
# --pose cpu and --pose gpu interleaved (A B A B), GI off so that the frame is mostly the pose.
#   bash scripts/bench-pose.sh [N] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-400}
out=${2:-build/bench-pose}
mkdir -p "$out"
python3 scripts/make-skinned-grid.py "$out" "$n"
for run in 1 2; do
    for pose in cpu gpu; do
        build/svogi bench "$out/skinned-grid.gltf" --animate --pose "$pose" --resolution 64 --size 160x90 --gi off \
            --frames 5 --warmup 1 --json "$out/pose-$pose-$run.json" --log-level warn >/dev/null
        python3 -c "import json,sys; j=json.load(open(sys.argv[1])); s=j['stage_ms']; print(sys.argv[2], sys.argv[3], 'animate %.2f ms, pose %.2f ms' % (s['animate']['median'], s.get('pose', {'median': 0})['median']))" "$out/pose-$pose-$run.json" "$pose" "$run"
    done
done
