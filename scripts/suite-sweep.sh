#!/usr/bin/env bash
# The generated room suite (tests/support/RoomSuite.h) measured with any svogi settings: each room's
# indirect-diffuse view (128x128, 128^3 unless told) against its cached CPU reference, one row per room, then
# the half's median and maximum relative MAE and median energy, with the ideal cone tracer's figures beside;
# then the leak of the sealed rooms (assets/scenes/sealed-room.gltf and the suite's four): the inside's
# indirect light over the sunlit outside's direct light.
# Only the tuning half (seeds 1-16) unless --held-out is given: try variants on the tuning half, then measure
# the held-out half once and report it apart (docs/quality.md).
#   bash scripts/suite-sweep.sh [--build DIR] [--held-out | --all] [--rooms 3,9,...] [--breakdown]
#                               [-- svogi render options]
# --breakdown: each room's MAE split by where its receivers face (up: floor and block tops, down: ceiling,
# +x / -x: the left / right wall, +z: the back wall; `svogi_suite breakdown`), and the half's mean of each part.
# e.g. bash scripts/suite-sweep.sh -- --footprint narrow;  SVOGI_SHADER_DIR=/tmp/variant bash scripts/suite-sweep.sh
# The RoomSuiteSweep test gives the same figures from the float images (these pass through .hdr files, whose
# 8-bit mantissas move a figure by up to about 0.003).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build" half=tuning rooms="" breakdown=0 extra=()
die() { echo "suite-sweep.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
    case "$1" in
        --build) [ $# -ge 2 ] || die "--build needs a folder"; build=$2; shift 2 ;;
        --held-out) half=held-out; shift ;;
        --all) half=all; shift ;;
        --breakdown) breakdown=1; shift ;;
        --rooms) [ $# -ge 2 ] || die "--rooms needs a list such as 3,9"; rooms=",$2,"; shift 2 ;;
        --) shift; extra=("$@"); break ;;
        *) die "unknown option '$1' (svogi's own options go after --)" ;;
    esac
done
svogi="$build/svogi" suite="$build/tests/svogi_suite"
[ -x "$svogi" ] || die "$svogi: not built (cmake --build $build)"
[ -x "$suite" ] || die "$suite: not built (configure with tests on)"
refs="$root/tests/suite/references"
resolution=(--resolution 128)
for a in "${extra[@]+"${extra[@]}"}"; do [ "$a" = --resolution ] && resolution=(); done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$suite" write "$work" >"$work/rooms.txt"

# "MAE ENERGY" of an image against a room's reference; empty when the tool fails (it says why).
figures() {
    local line
    line=$("$suite" compare "$1" "$2") || return 0
    sed -E 's/.*MAE ([0-9.]+), energy ([0-9.]+)/\1 \2/' <<<"$line"
}
maes=() energies=() ideals=()
while read -r name which _; do
    which=${which%:}
    case "$name" in room-*) ;; *) continue ;; esac
    [ "$half" = all ] || [ "$which" = "$half" ] || continue
    n=$((10#${name#room-}))
    [ -z "$rooms" ] || [[ "$rooms" == *",$n,"* ]] || continue
    "$svogi" render "$work/$name.gltf" --camera front --size 128x128 "${resolution[@]+"${resolution[@]}"}" \
        --view indirect-diffuse --log-level warn --out "$work/$name.hdr" "${extra[@]+"${extra[@]}"}" >/dev/null ||
        die "$name: svogi render failed"
    read -r mae energy <<<"$(figures "$name" "$work/$name.hdr")"
    read -r imae ienergy <<<"$(figures "$name" "$refs/$name-ideal.hdr")"
    if [ -z "$mae" ] || [ -z "$imae" ]; then die "$name: no figures"; fi
    [ ${#maes[@]} -gt 0 ] ||
        printf '| room | half | relative MAE | energy | ideal cones MAE | ideal energy |\n| --- | --- | ---: | ---: | ---: | ---: |\n'
    printf '| %s | %s | %s | %s | %s | %s |\n' "$name" "$which" "$mae" "$energy" "$imae" "$ienergy"
    if [ $breakdown = 1 ]; then
        "$svogi" render "$work/$name.gltf" --camera front --size 128x128 "${resolution[@]+"${resolution[@]}"}" \
            --view normal --log-level warn --out "$work/$name-normal.png" "${extra[@]+"${extra[@]}"}" >/dev/null ||
            die "$name: svogi render failed"
        "$suite" breakdown "$name" "$work/$name.hdr" "$work/$name-normal.png" | tee -a "$work/breakdown.txt" |
            awk '{printf "    MAE parts:"; for (i = 2; i < NF; i += 4) if ($(i+1) > 0) printf " %s %.3f (energy %.2f)", $i, $(i+2), $(i+3); print ""}'
    fi
    maes+=("$mae") energies+=("$energy") ideals+=("$imae")
done <"$work/rooms.txt"
[ ${#maes[@]} -gt 0 ] || die "no room of the $half half among rooms ${rooms:1:-1}"

median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
maximum() { printf '%s\n' "$@" | sort -g | tail -1; }
printf '%s (%d rooms): median MAE %.3f, max %.3f, median energy %.2f; ideal cones median %.3f, max %.3f\n' \
    "$half" ${#maes[@]} "$(median "${maes[@]}")" "$(maximum "${maes[@]}")" "$(median "${energies[@]}")" \
    "$(median "${ideals[@]}")" "$(maximum "${ideals[@]}")"
if [ $breakdown = 1 ]; then
    awk '{for (i = 2; i < NF; i += 4) {name[i] = $i; px[i] += $(i+1); part[i] += $(i+2)}}
         END {printf "mean MAE parts:"; for (i = 2; i < NF; i += 4) if (px[i] > 0)
             printf " %s %.3f (%.0f %% of the pixels)", name[i], part[i] / NR, 100 * px[i] / NR; print ""}' \
        "$work/breakdown.txt"
fi

[ -z "$rooms" ] || exit 0
while read -r name _; do
    name=${name%:}
    case "$name" in sealed-*) ;; *) continue ;; esac
    scene="$work/$name.gltf"
    [ "$name" != sealed-room ] || scene="$root/assets/scenes/sealed-room.gltf"
    for side in inside:indirect-diffuse outside:direct-diffuse; do
        "$svogi" render "$scene" --camera "${side%%:*}" --size 128x128 "${resolution[@]+"${resolution[@]}"}" \
            --view "${side#*:}" --log-level warn --out "$work/$name-${side%%:*}.hdr" "${extra[@]+"${extra[@]}"}" \
            >/dev/null || die "$name: svogi render failed"
    done
    leak=$("$suite" leak "$work/$name-inside.hdr" "$work/$name-outside.hdr") || die "$name: svogi_suite leak failed"
    echo "$name: $leak"
done < <(echo "sealed-room:"; cat "$work/rooms.txt")
