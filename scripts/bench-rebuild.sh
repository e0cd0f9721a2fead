#!/usr/bin/env bash
# The octree rebuild side by side (issue #11): a baseline commit built in its own worktree against this
# tree's compute and raster voxelizers, Sponza at 256^3 and 512^3 interleaved A B C A B C (three rounds), then
# one 1024^3 frame each. JSON per run into OUT (default build/bench-rebuild).
# Usage: scripts/bench-rebuild.sh [BASELINE_COMMIT [OUT]]   (baseline default c312465)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
base=${1:-c312465}
out=${2:-$root/build/bench-rebuild}
tree=$root/build/worktree-$base
if [ ! -x "$tree/build/svogi" ]; then
    [ -d "$tree" ] || git -C "$root" worktree add --detach "$tree" "$base"
    cmake -S "$tree" -B "$tree/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
    cmake --build "$tree/build" --target svogi
fi
mkdir -p "$out"
scene=$root/assets/sponza/Sponza.gltf
run() {  # run NAME BINARY RES FRAMES ARGS...
    local name=$1 bin=$2 res=$3 frames=$4; shift 4
    "$bin" bench "$scene" --resolution "$res" --size 64x64 --frames "$frames" --warmup 1 --json "$out/$name.json" \
        --log-level warn "$@" >/dev/null
}
for res in 256 512; do
    for round in 1 2 3; do
        run base-$res-$round "$tree/build/svogi" $res 5
        run compute-$res-$round "$root/build/svogi" $res 5
        run raster-$res-$round "$root/build/svogi" $res 5 --voxelizer raster
    done
done
run compute-1024-1 "$root/build/svogi" 1024 2
run base-1024-1 "$tree/build/svogi" 1024 2
python3 - "$out" <<'PY'
import glob, json, os, statistics, sys
runs = {}
for f in glob.glob(os.path.join(sys.argv[1], '*.json')):
    kind, res, _ = os.path.basename(f)[:-5].split('-')
    runs.setdefault((int(res), kind), []).append(json.load(open(f)))
print('resolution voxelizer  voxelize   build  leaves  mipmap  rebuild  working MB  (median ms of the runs)')
for (res, kind), js in sorted(runs.items()):
    med = lambda k: statistics.median(j['stage_ms'][k]['median'] for j in js)
    print(f"{res:>10} {kind:<9} {med('voxelize'):9.0f} {med('build'):7.0f} {med('leaves'):7.0f} "
          f"{med('mipmap'):7.0f} {med('rebuild'):8.0f} {js[0]['memory_mb']['working']:11.0f}")
PY
