#!/bin/sh
# The demo as an artist uses it: a real window under Xvfb, driven by
# xdotool's mouse and keys through the real menus, with every frame slowed
# to SLOW ms (--slow-frames) so that a quick key tap (press and release
# within one frame) is the normal case. The demo's --ui-probe file says
# where its widgets are and what state the model is in. Checks: each File
# menu path that would lose unsaved changes (New, a gallery style, Open...,
# Quit) asks first and does what the answer says; Enter typed in a text
# field within one slow frame still saves, opens and renames; brush mode
# (key B) strokes with the mouse, one undo step; File > Load head takes an
# OBJ; the window's size and a render setting are there again at the next
# start.
# Usage: window-test.sh BUILD_DIR. Run inside xvfb-run (run-demo-test.sh
# does); prints "ok"/"FAIL" lines and "N passed, N failed".
BUILD=${1:-build}
SLOW=${SLOW:-400}
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; }
out=$(mktemp -d)
probe=$out/probe
pid=
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$out"; }
trap cleanup EXIT
# HOME apart: the file dialogs start in its Documents folder
export HOME=$out/home
mkdir -p "$HOME/Documents"

# state KEY: a value of the probe's state line
state() { sed -n "s/^state .*\b$1=\([^ ]*\).*/\1/p" "$probe" 2>/dev/null; }
# wait_until TEST...: polls (every 0.1 s, at most 20 s) until TEST succeeds
wait_until() {
    n=0
    while ! "$@" >/dev/null 2>&1; do
        n=$((n + 1))
        [ $n -gt 200 ] && return 1
        sleep 0.1
    done
    return 0
}
has_item() { grep -q "^item $1 " "$probe"; }
has_window() { grep -q "^window $1 " "$probe"; }
no_window() { ! grep -q "^window $1 " "$probe"; }
state_is() { [ "$(state "$1")" = "$2" ]; }
state_not() { s=$(state "$1"); [ -n "$s" ] && [ "$s" != "$2" ]; }
# click LABEL: the item's centre, once the probe has it, with the left button
click() {
    wait_until has_item "$1" || { echo "    (no item $1 on the screen)"; sed 's/^/      /' "$probe" | head -${PROBE_LINES:-0}; return 1; }
    set -- $(awk -v n="$1" '$1 == "item" && $2 == n {printf "%d %d\n", ($3 + $5) / 2, ($4 + $6) / 2; exit}' "$probe")
    xdotool mousemove "$1" "$2" >/dev/null
    sleep 0.2
    xdotool click 1 >/dev/null
}
# menu ITEM...: File, then each item in turn
menu() {
    click File || return 1
    for m in "$@"; do
        if ! wait_until has_item "$m"; then echo "    (the menu has no $m)"; return 1; fi
        click "$m"
    done
}
# stroke X0 Y0 X1 Y1: a left-button drag in six steps, each held for a slow frame
stroke() {
    xdotool mousemove "$1" "$2"
    sleep 0.6
    xdotool mousedown 1
    sleep 0.6
    i=1
    while [ $i -le 6 ]; do
        xdotool mousemove $(($1 + ($3 - $1) * i / 6)) $(($2 + ($4 - $2) * i / 6))
        sleep 0.5
        i=$((i + 1))
    done
    xdotool mouseup 1
    sleep 0.6
}
# modified: select the next root (key N, over the 3D view) and twist it
# once with the Tools panel's button, so the model has unsaved changes
modify() {
    before=$(state selected)
    xdotool mousemove 640 400
    xdotool key n
    wait_until state_not selected "$before" || { echo "    (key N selected nothing)"; grep "^state" "$probe" | sed 's/^/      /'; return 1; }
    h=$(state hash)
    # the twist done (the model's hash moves), not only marked: the model may be modified already
    click "twist_+" && wait_until state_not hash "$h" && wait_until state_is modified 1
}

"$BUILD/hair-demo" --ui-probe "$probe" --state-dir "$out/state" --no-autosave --no-devices --slow-frames "$SLOW" --size 1280x800 \
    >"$out/log" 2>&1 &
pid=$!
if ! wait_until state_is clusters 1290; then
    bad "the demo starts (its window and the probe)"
    sed 's/^/    /' "$out/log"
    echo "$passed passed, $failed failed"
    exit 1
fi
start_hash=$(state hash)

if modify; then ok "a twist through the Tools panel marks the model modified"; else bad "a twist through the Tools panel marks the model modified"; fi

# File > New (bald) with unsaved changes: asked; Cancel keeps everything
if menu New_\(bald\) && wait_until has_window Unsaved_changes && click Cancel && wait_until no_window Unsaved_changes &&
   state_is modified 1 && state_is clusters 1290; then
    ok "File > New with unsaved changes asks first; Cancel keeps the model"
else
    bad "File > New with unsaved changes asks first; Cancel keeps the model"
fi
if menu New_\(bald\) && wait_until has_window Unsaved_changes && click Discard && wait_until state_is clusters 0 && state_is modified 0; then
    ok "File > New, Discard: a bald model"
else
    bad "File > New, Discard: a bald model"
fi

# File > New from the gallery > curly, from a model with changes
menu New_from_the_gallery default >/dev/null 2>&1
wait_until state_is clusters 1290
modify
if menu New_from_the_gallery curly && wait_until has_window Unsaved_changes && click Discard && wait_until state_is modified 0 &&
   state_not hash "$start_hash" && state_is clusters 1290; then
    ok "File > New from the gallery with unsaved changes asks first; Discard loads the style"
else
    bad "File > New from the gallery with unsaved changes asks first; Discard loads the style"
fi

# Save as: the path typed, Enter tapped within one slow frame
saved=$HOME/Documents/saved.hairmodel
modify
if menu Save_as... && wait_until has_window Save_model_as && sleep 1 && xdotool type --delay 30 "$saved" && sleep 1 &&
   xdotool key Return && wait_until test -s "$saved" && wait_until state_is path "$saved" && state_is modified 0; then
    ok "Save as: a path typed and Enter tapped within one slow frame saves the model"
else
    bad "Save as: a path typed and Enter tapped within one slow frame saves the model"
    grep "^state" "$probe" | sed 's/^/    /'
fi
saved_hash=$(state hash)

# rename with Enter: the selected cluster's name field
before=$(state selected)
xdotool mousemove 640 400
xdotool key n
if wait_until state_not selected "$before" && click name && sleep 0.5 && xdotool type --delay 30 "fringe" && sleep 0.6 && xdotool key Return &&
   wait_until state_is name fringe; then
    ok "rename: a name typed and Enter tapped within one slow frame renames the cluster"
else
    bad "rename: a name typed and Enter tapped within one slow frame renames the cluster"
    grep "^state\|^status\|^window" "$probe" | sed 's/^/    /'
fi

# File > Open... with unsaved changes: asked; Discard, then the browser
if menu Open... && wait_until has_window Unsaved_changes && click Discard && wait_until has_window Open_model && sleep 1 &&
   xdotool type --delay 30 "$saved" && sleep 1 && xdotool key Return && wait_until no_window Open_model &&
   wait_until state_is hash "$saved_hash" && state_is path "$saved" && state_is modified 0; then
    ok "File > Open... with unsaved changes asks first; Discard, then the file typed with Enter opens"
else
    bad "File > Open... with unsaved changes asks first; Discard, then the file typed with Enter opens"
    grep "^state" "$probe" | sed 's/^/    /'
fi

# brush mode from the keyboard, a stroke with the mouse over the hair: it
# changes the model, and one Ctrl+Z gives the saved model back
xdotool mousemove 640 400
xdotool key b
if wait_until state_is brush 1 && stroke 590 240 690 270 && wait_until state_is modified 1 && state_not hash "$saved_hash"; then
    ok "brush mode (key B): a mouse stroke over the hair changes the model"
else
    bad "brush mode (key B): a mouse stroke over the hair changes the model"
    grep "^state\|^status" "$probe" | sed 's/^/    /'
fi
xdotool key ctrl+z
if wait_until state_is hash "$saved_hash"; then ok "one Ctrl+Z undoes the whole stroke"; else bad "one Ctrl+Z undoes the whole stroke"; fi
xdotool key b
wait_until state_is brush 0 || bad "key B again leaves brush mode"

# File > Load head...: any OBJ, the path typed with Enter; the scalp is fitted to it
moved=$out/head-moved.obj
awk '$1 == "v" {printf "v %.3f %.3f %.3f\n", $2 + 30, $3 + 5, $4; next} {print}' assets/heads/lee_perry_smith.obj > "$moved"
if menu "Load_head_(.obj)..." && wait_until has_window Load_head && sleep 1 && xdotool type --delay 30 "$moved" && sleep 1 &&
   xdotool key Return && wait_until no_window Load_head && wait_until state_is head "$moved" && grep -q "^status head .*the scalp is fitted to it" "$probe"; then
    ok "File > Load head...: the OBJ typed with Enter is the head, the scalp fitted to it"
else
    bad "File > Load head...: the OBJ typed with Enter is the head, the scalp fitted to it"
    grep "^state\|^status\|^window" "$probe" | sed 's/^/    /'
fi

# remembered in the preferences: a render setting
if click "shadows_(opacity_maps)" && wait_until state_is shadows 0; then :; else echo "    (the shadows checkbox did not turn them off)"; grep "^state\|shadows" "$probe" | sed 's/^/      /'; fi

# File > Quit with unsaved changes: asked; Cancel stays, Discard quits
modify
if menu Quit && wait_until has_window Unsaved_changes && click Cancel && wait_until no_window Unsaved_changes && sleep 1 &&
   kill -0 "$pid" 2>/dev/null; then
    ok "File > Quit with unsaved changes asks first; Cancel keeps the demo open"
else
    bad "File > Quit with unsaved changes asks first; Cancel keeps the demo open"
    grep "^state\|^status\|^window" "$probe" | sed 's/^/    /'
fi
# ... and the window's size
xdotool windowsize "$(xdotool search --name 'libhair sculpting demo' | head -n 1)" 1200 760
wait_until grep -q "window=1200x760" "$probe"
if menu Quit && wait_until has_window Unsaved_changes && click Discard; then
    n=0
    while kill -0 "$pid" 2>/dev/null && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
    if ! kill -0 "$pid" 2>/dev/null && wait "$pid"; then
        ok "File > Quit, Discard: the demo ends, with status 0"
        pid=
    else
        bad "File > Quit, Discard: the demo ends, with status 0"
    fi
else
    bad "File > Quit, Discard: the demo ends, with status 0"
fi

# the next start: the window as it was left, the render settings kept
rm -f "$probe"
"$BUILD/hair-demo" --ui-probe "$probe" --state-dir "$out/state" --no-autosave --no-devices >"$out/log2" 2>&1 &
pid=$!
if wait_until state_is clusters 1290 && state_is window 1200x760 && state_is shadows 0 && grep -q '^window.geometry = .* 1200 760$' "$out/state/preferences"; then
    ok "the next start opens the window at the size it was left, with the render settings (preferences)"
else
    bad "the next start opens the window at the size it was left, with the render settings (preferences)"
    grep "^state" "$probe" | sed 's/^/    /'
    sed 's/^/    /' "$out/state/preferences" 2>/dev/null | grep "render\|window"
fi
xdotool mousemove 640 400 key ctrl+q >/dev/null
n=0
while kill -0 "$pid" 2>/dev/null && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
if ! kill -0 "$pid" 2>/dev/null; then ok "Ctrl+Q with nothing to save ends the demo"; pid=; else bad "Ctrl+Q with nothing to save ends the demo"; fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
