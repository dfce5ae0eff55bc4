#!/bin/sh
# tests/window/test_view_window.sh FACET SAMPLE SCRATCH: `facet view` in a real X window, on an
# Xvfb server of its own (a free display chosen by Xvfb -displayfd), driven by xdotool:
#  1. the first frame's --screenshot is byte for byte `facet render` of the same model and
#     options at the picture's size (the window's height less the 13-row status line), and with
#     --no-status at the window's size: the same settings give the same pixels;
#  2. a sheet with a file that cannot be read: its message in its cell, the others drawn, exit 1,
#     and the picture is `facet render`'s sheet;
#  3. a left drag of half the picture's height to the right turns the model 90 degrees about its
#     box centre: the S key's screenshot is `facet render --camera-azimuth-angle -90`; a
#     double-click on the background changes nothing, one on the model re-centres the view;
#     the wheel zooms; after a resize the picture is render's at the new size; with --mouse
#     thesis a left + right drag makes the same turn;
#     the menu bar: Display > wireframe clicked, the S key's screenshot is `facet render --mode
#     wireframe`; F12 writes the window as shown;
#  4. an idle window uses no CPU (event-driven: SDL_WaitEvent);
#  5. F12's picture is the window as shown: with --no-ui --no-status the S key's picture; with
#     the menu bar not (the bar is drawn), while the S key's picture stays the same;
#  6. the keys of frontends/viewer/view_keys.h (grid, modes, material, cut, cap, anaglyph, eye
#     separation, walkthrough: S walks there, F2 is the screenshot) through real key events, and
#     the P key's command line, run by the shell, writes the same picture as S.
#  7. --watch: a file replaced on disk is read again and drawn.
# Prints FAILED: WHY and exits 1 on the first failure; needs Xvfb and xdotool (scripts/setup.sh).
set -u
facet=$1 sample=$2 scratch=$3
mkdir -p "$scratch" || exit 1
rm -f "$scratch"/*.png "$scratch"/*.out

xvfb_pid="" view_pid=""
cleanup() {
    [ -n "$view_pid" ] && kill "$view_pid" 2>/dev/null
    [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
    wait 2>/dev/null
}
trap cleanup EXIT
fail() {
    echo "FAILED: $*"
    exit 1
}
for tool in Xvfb xdotool; do
    command -v $tool >/dev/null || fail "$tool is not installed (scripts/setup.sh installs it)"
done

Xvfb -displayfd 1 -screen 0 800x600x24 -nolisten tcp >"$scratch/display" 2>"$scratch/xvfb.log" &
xvfb_pid=$!
# wait_for SECONDS COMMAND...: until the command succeeds, or fail.
wait_for() {
    tries=$(($1 * 10))
    shift
    while ! "$@" 2>/dev/null; do
        tries=$((tries - 1))
        [ $tries -gt 0 ] || return 1
        sleep 0.1
    done
}
wait_for 20 grep -q '^[0-9][0-9]*$' "$scratch/display" ||
    fail "Xvfb did not start: $(cat "$scratch/xvfb.log")"
DISPLAY=:$(head -n 1 "$scratch/display")
# X11 only: SDL would otherwise fall back to a driver without a window, and the test would
# not see one.
SDL_VIDEODRIVER=x11
# The recent files go to the scratch folder, not the home of whoever runs the tests.
XDG_STATE_HOME=$scratch/state
export DISPLAY SDL_VIDEODRIVER XDG_STATE_HOME
echo "Xvfb on $DISPLAY"

same() { cmp "$1" "$2" >/dev/null || fail "$1 and $2 differ"; }

# 1. The first frame is what facet render writes.
options="--view iso --material gold --mode solid+edges --grid"
"$facet" view "$sample" --resolution 320,253 $options --screenshot "$scratch/first.png" \
    --exit-after-screenshot >"$scratch/first.out" 2>&1 || fail "view exited $?: $(cat "$scratch/first.out")"
grep -q "wrote $scratch/first.png (320x240)" "$scratch/first.out" || fail "$(cat "$scratch/first.out")"
"$facet" render "$sample" --resolution 320,240 $options -o "$scratch/render.png" >/dev/null ||
    fail "render failed"
same "$scratch/first.png" "$scratch/render.png"
"$facet" view "$sample" --resolution 320,240 $options --no-status --screenshot "$scratch/nostatus.png" \
    --exit-after-screenshot >/dev/null 2>&1 || fail "view --no-status failed"
same "$scratch/nostatus.png" "$scratch/render.png"
echo "ok: the window's first frame is facet render's picture"

# 2. A sheet with a file that cannot be read.
missing="$scratch/missing.stl"
"$facet" view "$sample" "$missing" --resolution 320,253 --screenshot "$scratch/sheet.png" \
    --exit-after-screenshot >"$scratch/sheet.out" 2>&1
code=$?
[ $code -eq 1 ] || fail "view with a missing file exited $code, not 1"
grep -q "$missing: error: cannot open" "$scratch/sheet.out" || fail "no error on stderr: $(cat "$scratch/sheet.out")"
"$facet" render "$sample" "$missing" --resolution 320,240 -o "$scratch/sheet_render.png" >/dev/null 2>&1
same "$scratch/sheet.png" "$scratch/sheet_render.png"
echo "ok: a file that fails shows its message in its cell, the sheet is facet render's"

# 3. Mouse and keys in a live window.
"$facet" view "$sample" --resolution 320,253 --screenshot "$scratch/live.png" >"$scratch/live.out" 2>&1 &
view_pid=$!
# shots N: the window has written its Nth screenshot.
shots() { [ "$(grep -c "wrote $scratch/live.png" "$scratch/live.out")" -ge "$1" ]; }
wait_for 20 shots 1 || fail "no first screenshot: $(cat "$scratch/live.out")"
window=$(xdotool search --name "facet view: bracket.stl" | head -n 1)
[ -n "$window" ] || fail "no window named 'facet view: bracket.stl'"
cp "$scratch/live.png" "$scratch/live_start.png"
# snap N: press S and wait for the Nth screenshot.
snap() {
    xdotool key --window "$window" s
    wait_for 20 shots "$1" || fail "screenshot $1 not written"
}

# A double-click on the background (the bottom-left corner, below the menu bar) picks nothing.
xdotool mousemove --window "$window" 2 236 click --repeat 2 --delay 50 1
snap 2
same "$scratch/live.png" "$scratch/live_start.png"

# One motion event of 120 pixels (half of the 240-row picture): 90 degrees, exactly.
xdotool mousemove --window "$window" 100 100 mousedown 1
xdotool mousemove --window "$window" 220 100
xdotool mouseup 1
snap 3
cp "$scratch/live.png" "$scratch/live_turned.png"
"$facet" render "$sample" --resolution 320,240 --camera-azimuth-angle -90 -o "$scratch/turned.png" >/dev/null
same "$scratch/live_turned.png" "$scratch/turned.png"

# R resets to the start picture.
xdotool key --window "$window" r
snap 4
same "$scratch/live.png" "$scratch/live_start.png"

# A double-click on the model (left of the centre) re-centres: the picture moves.
xdotool mousemove --window "$window" 100 120 click --repeat 2 --delay 50 1
snap 5
cmp -s "$scratch/live.png" "$scratch/live_start.png" && fail "a double-click on the model changed nothing"
echo "ok: drag, reset, double-click on the background and on the model"

# The wheel (button 4: up, away from the user) zooms in: the model grows, so fewer background
# pixels; R again, then a resize redraws at the new size.
xdotool key --window "$window" r
xdotool mousemove --window "$window" 160 120 click 4
snap 6
cmp -s "$scratch/live.png" "$scratch/live_start.png" && fail "the wheel changed nothing"
xdotool key --window "$window" r
# (480 wide: the seven menus fit on the bar; narrower windows get them in one "Menu".)
xdotool windowsize "$window" 480 373
wait_for 10 sh -c "xdotool getwindowgeometry $window | grep -q 'Geometry: 480x373'" ||
    fail "the window was not resized"
snap 7
grep -q "wrote $scratch/live.png (480x360)" "$scratch/live.out" || fail "no 480x360 picture after the resize"
"$facet" render "$sample" --resolution 480,360 -o "$scratch/resized.png" >/dev/null
same "$scratch/live.png" "$scratch/resized.png"
echo "ok: wheel zoom, resize"

# The menu bar: Display, then wireframe (the places tests/frontends/test_view_menus.cpp
# WhereTheWindowTestClicks checks: Display x 92-157, y 1-18; its wireframe item x 95-309,
# y 59-76). A pause after each move lets the window draw a UI frame with the cursor there.
xdotool mousemove --window "$window" 124 9
sleep 0.3
xdotool click 1
sleep 0.3
xdotool mousemove --window "$window" 160 67
sleep 0.3
xdotool click 1
snap 8
"$facet" render "$sample" --resolution 480,360 --mode wireframe -o "$scratch/wireframe.png" >/dev/null
same "$scratch/live.png" "$scratch/wireframe.png"
xdotool key --window "$window" F12
wait_for 20 grep -q "wrote $scratch/live-window.png (480x373)" "$scratch/live.out" ||
    fail "F12 wrote no 480x373 window screenshot: $(cat "$scratch/live.out")"
echo "ok: Display > wireframe from the menu bar is facet render --mode wireframe; F12"

# 4. Idle: no CPU time over two seconds (clock ticks of /proc/PID/stat, 14 + 15).
ticks() { awk '{print $14 + $15}' "/proc/$view_pid/stat"; }
before=$(ticks)
sleep 2
after=$(ticks)
[ $((after - before)) -le 2 ] || fail "an idle window used $((after - before)) clock ticks in 2 s"
echo "ok: idle window used $((after - before)) clock ticks in 2 s"

xdotool key --window "$window" q 2>/dev/null # the window may be gone before the key-up
wait_for 10 sh -c "! kill -0 $view_pid" || fail "Q did not close the window"
wait "$view_pid"
code=$?
view_pid=""
[ $code -eq 0 ] || fail "view exited $code after Q"

# The thesis' map: left + right drag rotates (the same 90 degrees), Esc quits.
"$facet" view "$sample" --resolution 320,253 --mouse thesis --screenshot "$scratch/live.png" \
    >"$scratch/live.out" 2>&1 &
view_pid=$!
wait_for 20 shots 1 || fail "no first screenshot with --mouse thesis"
window=$(xdotool search --name "facet view: bracket.stl" | head -n 1)
xdotool mousemove --window "$window" 100 100 mousedown 1 mousedown 3
xdotool mousemove --window "$window" 220 100
xdotool mouseup 3 mouseup 1
snap 2
same "$scratch/live.png" "$scratch/turned.png"
xdotool key --window "$window" Escape 2>/dev/null
wait_for 10 sh -c "! kill -0 $view_pid" || fail "Esc did not close the window"
wait "$view_pid"
view_pid=""
echo "ok: --mouse thesis, left + right drag rotates"

# 5. F12: the window as shown. shot NAME OPTIONS...: a window of 320x240, its first S picture
# as NAME.png, then F12's as NAME-window.png, then Q.
shot() {
    name=$1
    shift
    "$facet" view "$sample" --resolution 320,240 --no-status "$@" --screenshot "$scratch/$name.png" \
        >"$scratch/$name.out" 2>&1 &
    view_pid=$!
    wait_for 20 grep -q "wrote $scratch/$name.png (320x240)" "$scratch/$name.out" ||
        fail "no first screenshot of $name: $(cat "$scratch/$name.out")"
    window=$(xdotool search --name "facet view: bracket.stl" | head -n 1)
    xdotool key --window "$window" F12
    wait_for 20 grep -q "wrote $scratch/$name-window.png (320x240)" "$scratch/$name.out" ||
        fail "no window screenshot of $name: $(cat "$scratch/$name.out")"
    xdotool key --window "$window" q 2>/dev/null
    wait_for 10 sh -c "! kill -0 $view_pid" || fail "Q did not close the window"
    wait "$view_pid"
    view_pid=""
}
shot noui --no-ui
same "$scratch/noui-window.png" "$scratch/noui.png"
shot ui
same "$scratch/ui.png" "$scratch/noui.png"
cmp -s "$scratch/ui-window.png" "$scratch/noui.png" && fail "F12's window has no menu bar"
echo "ok: F12 writes the window as shown: the menu bar on the model, none with --no-ui"

# 6. The keys of frontends/viewer/view_keys.h through real key events, and P's command line:
# run by the shell, it writes the S (F2) key's picture byte for byte.
"$facet" view "$sample" --resolution 320,253 --screenshot "$scratch/keys.png" >"$scratch/keys.out" 2>&1 &
view_pid=$!
keyshots() { [ "$(grep -c "wrote $scratch/keys.png" "$scratch/keys.out")" -ge "$1" ]; }
wait_for 20 keyshots 1 || fail "no first screenshot: $(cat "$scratch/keys.out")"
window=$(xdotool search --name "facet view: bracket.stl" | head -n 1)
# print_matches N: P's Nth line, run as given, writes the picture last written.
print_matches() {
    xdotool key --window "$window" p
    wait_for 20 sh -c "[ \$(grep -c '^facet render ' '$scratch/keys.out') -ge $1 ]" ||
        fail "P printed no command line: $(cat "$scratch/keys.out")"
    cp "$scratch/keys.png" "$scratch/keys_window.png"
    line=$(grep '^facet render ' "$scratch/keys.out" | sed -n "$1p")
    eval "\"\$facet\" ${line#facet }" >/dev/null || fail "the printed command failed: $line"
    same "$scratch/keys.png" "$scratch/keys_window.png"
}
for key in g Tab Tab n n c x period v e Right; do xdotool key --window "$window" "$key"; done
xdotool mousemove --window "$window" 100 100 mousedown 1
xdotool mousemove --window "$window" 140 80
xdotool mouseup 1
xdotool key --window "$window" s
wait_for 20 keyshots 2 || fail "S wrote no screenshot"
print_matches 1
# Walkthrough: S walks back (no screenshot), F2 writes it.
for key in e space Up Up Left Prior s; do xdotool key --window "$window" "$key"; done
xdotool key --window "$window" F2
wait_for 20 keyshots 3 || fail "F2 wrote no screenshot in walkthrough"
sleep 0.5
[ "$(grep -c "wrote $scratch/keys.png" "$scratch/keys.out")" -eq 3 ] ||
    fail "S wrote a screenshot in walkthrough"
print_matches 2
xdotool key --window "$window" q 2>/dev/null
wait_for 10 sh -c "! kill -0 $view_pid" || fail "Q did not close the window"
wait "$view_pid"
view_pid=""
echo "ok: the settings and walkthrough keys; P's command line renders the same picture"

# 7. --watch: a file replaced on disk is read again and drawn; the S key's picture is then
# facet render's of the new file.
watched="$scratch/watched.stl"
cp "$sample" "$watched"
"$facet" view "$watched" --resolution 320,253 --watch --screenshot "$scratch/watch.png" \
    >"$scratch/watch.out" 2>&1 &
view_pid=$!
wait_for 20 grep -q "wrote $scratch/watch.png" "$scratch/watch.out" ||
    fail "no first screenshot with --watch: $(cat "$scratch/watch.out")"
window=$(xdotool search --name "facet view: watched.stl" | head -n 1)
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' \
    >"$scratch/triangle.stl"
cp "$scratch/triangle.stl" "$watched.tmp" && mv "$watched.tmp" "$watched"
wait_for 10 grep -q "$watched: changed on disk" "$scratch/watch.out" ||
    fail "the changed file was not read again: $(cat "$scratch/watch.out")"
xdotool key --window "$window" s
wait_for 20 sh -c "[ \$(grep -c 'wrote $scratch/watch.png' '$scratch/watch.out') -ge 2 ]" ||
    fail "no screenshot after the reload"
"$facet" render "$scratch/triangle.stl" --resolution 320,240 -o "$scratch/triangle.png" >/dev/null
same "$scratch/watch.png" "$scratch/triangle.png"
xdotool key --window "$window" q 2>/dev/null
wait_for 10 sh -c "! kill -0 $view_pid" || fail "Q did not close the window"
wait "$view_pid"
view_pid=""
echo "ok: --watch reads a file replaced on disk again"
echo "PASSED"
