#!/usr/bin/env bash
# Renders a fixed set of images (every view, Sponza and the rooms, the trace and footprint variants, the
# panel) with one svogi binary into a folder. Two folders from two builds compare with `cmp`: a change meant
# to leave behaviour alone (a refactor) must give the same bytes.
#   bash scripts/render-set.sh BUILD/svogi OUT_DIR
set -euo pipefail
svogi=$1; out=$2
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"
r() {  # r NAME SCENE ARGS...
    local name=$1 scene=$2; shift 2
    "$svogi" render "$root/$scene" --log-level warn --out "$out/$name" "$@" >/dev/null
}
rooms=(cornell-sun cornell-emissive sealed-room)
for room in "${rooms[@]}"; do
    for v in final direct-diffuse indirect-diffuse indirect-specular ao albedo normal depth; do
        r "$room-$v.hdr" "assets/scenes/$room.gltf" --size 64x64 --resolution 64 --view "$v"
    done
done
r cornell-sun-final.png assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64
r cornell-sun-half.hdr assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --trace half --view indirect-diffuse
r cornell-sun-narrow.hdr assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --footprint narrow --view indirect-diffuse
r cornell-sun-cones.hdr assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --cones 12 --aperture 40 --view indirect-diffuse
r cornell-sun-thin.hdr assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --voxelization thin
r cornell-sun-gioff.hdr assets/scenes/cornell-sun.gltf --size 64x64 --gi off
r cornell-sun-voxels3.png assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --view voxels:3
r cornell-sun-fragments.png assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --view fragments
r cornell-sun-sun.hdr assets/scenes/cornell-sun.gltf --size 64x64 --resolution 64 --sun 30,50,5
r sponza-final.hdr assets/sponza/Sponza.gltf --size 160x90 --resolution 128
r sponza-final.png assets/sponza/Sponza.gltf --size 160x90 --resolution 128
r sponza-indirect.hdr assets/sponza/Sponza.gltf --size 160x90 --resolution 128 --view indirect-diffuse
r sponza-specular.hdr assets/sponza/Sponza.gltf --size 160x90 --resolution 128 --view indirect-specular
r sponza-voxels5.png assets/sponza/Sponza.gltf --size 160x90 --resolution 128 --view voxels:5
