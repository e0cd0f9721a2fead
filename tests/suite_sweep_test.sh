#!/usr/bin/env bash
# scripts/suite-sweep.sh: the suite measured through the command line. Two rooms, one of each half, within
# the bounds RoomSuite.HandfulOfRooms holds them to (tests/gpu/RoomSuiteTest.cpp); the held-out half only
# when asked for; the sealed room's leak; `svogi_suite ideal` against the cached ideal; one-line errors.
set -u
root=$1; build=$2
sweep="$root/scripts/suite-sweep.sh"
fail=0
check() {  # check "what" condition...
    local what=$1; shift
    if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fail=1; fi
}

out=$(bash "$sweep" --build "$build" --all --rooms 9,23 2>&1); rc=$?
echo "$out"
check "two rooms measured" test $rc -eq 0 -a "$(grep -c '^| room-' <<<"$out")" -eq 2
mae() { awk -F'|' -v r="$1" '$2 ~ r {gsub(/ /, "", $4); print $4}' <<<"$out"; }
within() { awk -v v="$1" -v b="$2" 'BEGIN {exit !(v != "" && v + 0 > 0 && v + 0 <= b)}'; }
check "room-09 (tuning) within 0.38" within "$(mae room-09)" 0.38
check "room-23 (held out) within 0.32" within "$(mae room-23)" 0.32
check "summary line" grep -q '^all (2 rooms): median MAE' <<<"$out"

# The breakdown's parts add up to the room's MAE (each part rounded to 0.001).
out=$(bash "$sweep" --build "$build" --rooms 9 --breakdown 2>&1)
total=$(awk -F'|' '/^\| room-09/ {print $4 + 0}' <<<"$out")
parts=$(awk '/^    MAE parts:/ {for (i = 3; i <= NF; i += 4) s += $(i+1)} END {print s + 0}' <<<"$out")
check "breakdown parts $parts add up to the MAE $total" \
    awk -v a="$parts" -v b="$total" 'BEGIN {exit !(b > 0 && a - b < 0.004 && b - a < 0.004)}'
# ... and the normals were read: the back wall is a part of its own, and no pixel is left without a surface.
line=$(grep '^    MAE parts:' <<<"$out")
check "breakdown finds the back wall: $line" grep -q ' +z [0-9.]* (energy' <<<"$line"
check "breakdown leaves no pixel without a surface" test "$(grep -c ' none ' <<<"$line")" -eq 0

# The sealed room's leak through svogi_suite leak, within IndirectAccuracyTest's 2 %.
sealed="$root/assets/scenes/sealed-room.gltf" tmp=$(mktemp -d)
"$build/svogi" render "$sealed" --camera inside --size 128x128 --resolution 128 --view indirect-diffuse \
    --log-level warn --out "$tmp/in.hdr" >/dev/null
"$build/svogi" render "$sealed" --camera outside --size 128x128 --resolution 128 --view direct-diffuse \
    --log-level warn --out "$tmp/out.hdr" >/dev/null
leak=$("$build/tests/svogi_suite" leak "$tmp/in.hdr" "$tmp/out.hdr" | sed -E 's/leak ([0-9.]+) %/\1/')
rm -rf "$tmp"
check "sealed room leaks $leak %, within 2 %" within "$leak" 2.0

# svogi_suite ideal with the default cones gives the cached ideal image, bit for bit; a cone set it cannot lay
# out is a one-line error.
tmp=$(mktemp -d)
"$build/tests/svogi_suite" ideal 9 12 45 "$tmp/ideal.hdr"
same=$("$build/tests/svogi_suite" compare "$root/tests/suite/references/room-09-ideal.hdr" "$tmp/ideal.hdr")
rm -rf "$tmp"
check "ideal 9 12 45 is the cached room-09 ideal: $same" grep -q 'relative MAE 0.000, energy 1.00' <<<"$same"
# ideal-rings splits that image by ring and loses no cone: its rings together are `ideal`'s image.
tmp=$(mktemp -d)
"$build/tests/svogi_suite" ideal 9 12 45 "$tmp/ideal.hdr" 64
"$build/tests/svogi_suite" ideal-rings 9 "$tmp/room-09" 64
same=$("$build/tests/svogi_suite" compare "$tmp/ideal.hdr" "$tmp/room-09-all.hdr")
outer=$("$build/tests/svogi_suite" compare "$tmp/ideal.hdr" "$tmp/room-09-ring2.hdr")
rm -rf "$tmp"
check "ideal-rings 9: the rings together are ideal's image: $same" grep -q 'relative MAE 0.00[0-2], energy 1.00' <<<"$same"
check "ideal-rings 9: the outer ring alone is not: $outer" grep -vq 'energy 1.00' <<<"$outer"
msg=$("$build/tests/svogi_suite" ideal 9 17 45 /dev/null 2>&1 >/dev/null); rc=$?
check "ideal with 17 cones: $msg" test $rc -ne 0 -a "$(grep -c . <<<"$msg")" -eq 1
msg=$("$build/tests/svogi_suite" ideal 9 12x 45 /dev/null 2>&1 >/dev/null); rc=$?
check "ideal with 12x cones: $msg" test $rc -ne 0 -a "$msg" = "svogi_suite: CONES '12x' is not a whole number"

# scripts/ring-errors.py: a room's row and the mean, nine figures each (few rays: only that it runs through).
rings=$(python3 "$root/scripts/ring-errors.py" --build "$build" --rooms 7 --rays 8 2>&1)
check "ring-errors.py --rooms 7: a row and the mean" test "$(grep -cE '^(room-07|mean) +([-+]?[0-9.]+[ |,]+){8}[0-9.]+$' <<<"$rings")" -eq 2
msg=$(python3 "$root/scripts/ring-errors.py" --build "$build" --rays 8x 2>&1 >/dev/null); rc=$?
check "ring-errors.py --rays 8x: $msg" test $rc -ne 0 -a "$msg" = "ring-errors.py: --rays '8x' is not a list of whole numbers"
msg=$(bash "$sweep" --build "$build" --rooms 23 2>&1 >/dev/null); rc=$?
check "the held-out half only when asked: $msg" test $rc -eq 2 -a "$msg" = "suite-sweep.sh: no room of the tuning half among rooms 23"
msg=$(bash "$sweep" --build "$build" --bogus 2>&1 >/dev/null); rc=$?
check "unknown option: $msg" test $rc -eq 2 -a "$(grep -c . <<<"$msg")" -eq 1
exit $fail
