#!/bin/sh
# tests/window/test_view_script.sh FACET SAMPLE SCRATCH: `facet view --script` on SDL's dummy
# video driver (SDL_VIDEODRIVER=dummy: a window and its surface in memory, no display, no
# Xvfb), label `headless`. The script's events are real SDL events through the window's own
# input path; each picture is compared byte for byte with `facet render` of the same state:
#  1. a bad script is refused before the window opens (exit 2, --script FILE:LINE: problem);
#  2. the first frame, a left drag of half the height (90 degrees), with --mouse thesis a
#     left + right drag, the view keys, R, the S key, a resize, the menu bar's Display >
#     wireframe clicked, files dropped (Shift: added as a tile), the wheel and double-clicks;
#  3. measuring: M, two clicks on the bracket's corners print the exact distance; the overlay is
#     on the window screenshot, not on the picture; Escape leaves the mode, a second one quits.
# Prints FAILED: WHY and exits 1 on the first failure.
set -u
facet=$1 sample=$2 scratch=$3
mkdir -p "$scratch" || exit 1
rm -f "$scratch"/*.png "$scratch"/*.out "$scratch"/*.txt
SDL_VIDEODRIVER=dummy
export SDL_VIDEODRIVER

fail() {
    echo "FAILED: $*"
    exit 1
}
same() { cmp "$1" "$2" >/dev/null || fail "$1 and $2 differ"; }
differ() { cmp -s "$1" "$2" && fail "$1 and $2 are the same"; }
render() { # render NAME OPTIONS...: facet render of the sample into NAME.png
    name=$1
    shift
    "$facet" render "$sample" "$@" -o "$scratch/$name.png" >/dev/null 2>&1 || fail "render $name failed"
}
# play NAME [OPTIONS...] < SCRIPT: facet view of the sample at 320x253 (a 320x240 picture above
# the status line; $window_size when set), the script from stdin, stdout in NAME.out; fails
# unless it exits 0.
play() {
    name=$1
    shift
    cat >"$scratch/$name.txt"
    "$facet" view "$sample" --resolution "${window_size:-320,253}" "$@" --script "$scratch/$name.txt" \
        >"$scratch/$name.out" 2>"$scratch/$name.err" ||
        fail "view $name exited $?: $(cat "$scratch/$name.out" "$scratch/$name.err")"
}

# 1. Bad scripts: exit 2 naming --script, the file and the line, before any window (the video
# driver named here does not exist: opening a window would exit 1).
printf 'wait\nmove 10\n' >"$scratch/bad.txt"
SDL_VIDEODRIVER=none-such "$facet" view "$sample" --script "$scratch/bad.txt" >"$scratch/bad.out" 2>&1
code=$?
[ $code -eq 2 ] || fail "a bad script exited $code, not 2: $(cat "$scratch/bad.out")"
grep -q "^--script: $scratch/bad.txt:2: too few words: expected move X Y" "$scratch/bad.out" ||
    fail "no --script FILE:LINE message: $(cat "$scratch/bad.out")"
SDL_VIDEODRIVER=none-such "$facet" view "$sample" --script "$scratch/missing.txt" >"$scratch/bad.out" 2>&1
code=$?
[ $code -eq 2 ] || fail "a missing script exited $code, not 2"
grep -q "^--script: $scratch/missing.txt: error: no such regular file" "$scratch/bad.out" ||
    fail "no message for a missing script: $(cat "$scratch/bad.out")"
echo "ok: bad scripts exit 2 before the window opens"

# 2. The first frame; a left drag of 120 pixels (half the 240-row picture): 90 degrees; the
# view keys, R; a resize.
render start --resolution 320,240
render turned --resolution 320,240 --camera-azimuth-angle -90
render back --resolution 320,240 --view back
render resized --resolution 480,360
render wireframe --resolution 480,360 --mode wireframe
play camera --screenshot "$scratch/keys.png" <<SCRIPT
# the first frame
screenshot $scratch/first.png
drag left 100 100 220 100
screenshot $scratch/dragged.png
key 2
screenshot $scratch/back_view.png
key R
wait
screenshot $scratch/reset.png
resize 480 373
screenshot $scratch/resized_view.png
# the menu bar (480 wide: the seven menus fit): Display, then its wireframe item
# (tests/frontends/test_view_menus.cpp WhereTheWindowTestClicks); ImGui sees the cursor in the frame after a move, so wait first.
move 124 9
wait
click left
wait
move 160 67
wait
click left
wait
key S
wait
quit
SCRIPT
same "$scratch/first.png" "$scratch/start.png"
same "$scratch/dragged.png" "$scratch/turned.png"
same "$scratch/back_view.png" "$scratch/back.png"
same "$scratch/reset.png" "$scratch/start.png"
same "$scratch/resized_view.png" "$scratch/resized.png"
grep -q "wrote $scratch/resized_view.png (480x360)" "$scratch/camera.out" || fail "no 480x360 picture after the resize"
grep -q "wrote $scratch/keys.png (480x360)" "$scratch/camera.out" ||
    fail "the S key wrote nothing: $(cat "$scratch/camera.out")"
same "$scratch/keys.png" "$scratch/wireframe.png"
echo "ok: first frame, left drag, view keys, R, resize, Display > wireframe and S as facet render"

# --mouse thesis: left + right drag rotates (the same 90 degrees); left drag translates.
play thesis --mouse thesis --frame-stats <<SCRIPT
drag left+right 100 100 220 100
screenshot $scratch/thesis_turned.png
key R
drag left 100 100 140 100 4
screenshot $scratch/thesis_panned.png
quit
SCRIPT
same "$scratch/thesis_turned.png" "$scratch/turned.png"
differ "$scratch/thesis_panned.png" "$scratch/start.png"
differ "$scratch/thesis_panned.png" "$scratch/turned.png"
# --frame-stats: the frames shown (at least the start, the turn, R and the pan), on stderr.
grep -q "^facet view: [4-9][0-9]* frames shown" "$scratch/thesis.err" ||
    fail "no --frame-stats summary: $(cat "$scratch/thesis.err")"
echo "ok: --mouse thesis, left + right drag rotates, left drag pans; --frame-stats"

# Drops: a file replaces the model; with Shift it is added as a tile: facet render's sheet of
# both. The wheel zooms (R returns); a double-click on the background changes nothing, one on
# the model re-centres.
"$facet" render "$sample" "$sample" --resolution 320,240 -o "$scratch/sheet.png" >/dev/null ||
    fail "render of the sheet failed"
play drops <<SCRIPT
drop $sample
screenshot $scratch/dropped.png
drop $sample shift
screenshot $scratch/tiled.png
drop $sample
# the camera moves from the last frame's: wait for the new model's first one
wait
wheel 1 160 120
screenshot $scratch/wheel.png
key R
double-click left 2 236
screenshot $scratch/background.png
double-click left 100 120
screenshot $scratch/recentred.png
quit
SCRIPT
same "$scratch/dropped.png" "$scratch/start.png"
same "$scratch/tiled.png" "$scratch/sheet.png"
differ "$scratch/wheel.png" "$scratch/start.png"
same "$scratch/background.png" "$scratch/start.png"
differ "$scratch/recentred.png" "$scratch/start.png"
echo "ok: drops (Shift adds a tile), wheel, double-clicks"

# 3. Measuring: M; a drag still turns the model and measures nothing; two clicks on the pixels
# of the plate's corners (-60, -25, 10) and (60, 25, 10) snap to them: the exact distance. The
# picture stays the model's; the window shows the line. Shift: no snap. Escape leaves the
# mode, the second Escape quits. Without the status line (its frame time changes), the window
# is the 320x240 picture with the menu bar.
window_size=320,240
play measure --no-status <<SCRIPT
window-screenshot $scratch/start_window.png
key M
drag left 100 100 220 100
screenshot $scratch/measure_turned.png
key R
wait
click left 28 174
click left 291 65
wait
screenshot $scratch/measure_picture.png
window-screenshot $scratch/measure_window.png
click left 100 120 shift
click left 200 121 shift
key Escape
wait
window-screenshot $scratch/left_mode.png
key Escape
wait
screenshot $scratch/never.png
SCRIPT
same "$scratch/measure_turned.png" "$scratch/turned.png"
[ "$(grep -c '^distance ' "$scratch/measure.out")" -eq 2 ] ||
    fail "not two measurements: $(cat "$scratch/measure.out")"
grep -qx 'distance 130 (120, 50, 0) from (-60, -25, 10) to (60, 25, 10)' "$scratch/measure.out" ||
    fail "no exact corner-to-corner distance: $(cat "$scratch/measure.out")"
shifted=$(grep '^distance ' "$scratch/measure.out" | tail -n 1)
case "$shifted" in
*"(-60, -25, 10)"* | *"(60, 25, 10)"*) fail "the Shift clicks snapped to the corners: $shifted" ;;
*", 10) to ("*", 10)") ;;
*) fail "the Shift measurement is not on the plate's top face: $shifted" ;;
esac
same "$scratch/measure_picture.png" "$scratch/start.png"
differ "$scratch/measure_window.png" "$scratch/start_window.png"
same "$scratch/left_mode.png" "$scratch/start_window.png"
[ -e "$scratch/never.png" ] && fail "the second Escape did not quit"
echo "ok: measure mode: exact distance between the corners on stdout, the line on the window only, Esc"
window_size=

# The wheel zooms in toward the cursor, measured: the surface point under the cursor stays
# there (its x to 6 digits), and the same two pixels now span less of the plate.
play wheel <<SCRIPT
key M
wait
click left 100 120 shift
click left 220 120 shift
wheel 1 100 120
wait
click left 100 120 shift
click left 220 120 shift
quit
SCRIPT
grep '^distance ' "$scratch/wheel.out" | tr -d '(),' | awk '
    NR == 1 { d1 = $2; x1 = $7 }
    NR == 2 { d2 = $2; x2 = $7 }
    END { exit !(NR == 2 && x1 == x2 && d2 < d1) }' ||
    fail "the wheel did not zoom toward the cursor: $(cat "$scratch/wheel.out")"
echo "ok: the wheel zooms in toward the cursor (measured)"
echo "PASSED"
