#!/bin/sh
# The demo under Xvfb (Mesa's software GL): runs tests/demo/basic.script
# headless, then checks its screenshots with compare-shots (hair region not
# empty, a twist changes it, undo gives the first picture back) and the
# files it wrote; tests/demo/scalp.script, a density stroke and a parting
# each changing the picture and undone in one step; then
# tests/demo/brush.script, a stroke of every brush
# tool, each changing the picture and undone in one step bit for bit; then
# tests/demo/devices.script, which replays recorded pen
# and 3D-mouse streams (tests/demo/*.hid) into the demo, and checks what
# they did to the model, each undone in one step bit for bit; then the
# level of detail (tests/demo/lod.script), the panels at three sizes
# (layout.script), the head (head.script), the demo's level-of-detail
# logic alone (test-view-lod), and the real window driven by xdotool
# through its menus with slow frames (window-test.sh). Usage:
# run-demo-test.sh BUILD_DIR. Prints "N passed, N failed, N skipped";
# without xvfb-run (`make deps` installs it) the whole suite is one skip,
# never a pass.
BUILD=${1:-build}
demo="$BUILD/hair-demo"
cmp="$BUILD/demo/compare-shots"
if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "SKIP demo: xvfb-run is not installed (make deps installs xvfb)"
    echo "demo: 0 passed, 0 failed, 1 skipped"
    exit 0
fi
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; }

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sed "s#OUT#$out#g" tests/demo/basic.script > "$out/basic.script"
if log=$(timeout 60 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/basic.script" --frames 2 \
        --screenshot "$out/final.png" 2>&1); then
    ok "scripted session runs (load, save, select, twist, undo, subdivide, curl, redo, copy/paste, open, export)"
else
    bad "scripted session runs"
    printf '%s\n' "$log" | tail -n 20 | sed 's/^/    /'
fi
for f in head.exr before.exr twist.exr undo.exr fill.exr final.png model.hairmodel strands.obj; do
    if [ -s "$out/$f" ]; then ok "wrote $f"; else bad "wrote $f"; fi
done
if [ -s "$out/strands.obj" ] && [ "$(grep -c '^l ' "$out/strands.obj")" = 5000 ]; then ok "OBJ export has 5000 polylines"; else bad "OBJ export has 5000 polylines"; fi
# tally COMMAND...: a checker's "ok"/"FAIL" lines, and its "N passed, N
# failed" added to the totals
tally() {
    res=$("$@" 2>&1)
    printf '%s\n' "$res" | grep -v 'passed,'
    p=$(printf '%s\n' "$res" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1/p')
    f=$(printf '%s\n' "$res" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\2/p')
    [ -n "$p" ] || { p=0; f=1; }
    passed=$((passed + p))
    failed=$((failed + f))
}
shots() { tally "$cmp" "$@"; }
shots "$out/head.exr" "$out/before.exr" "$out/twist.exr" "$out/undo.exr"
shots --fill "$out/head.exr" "$out/before.exr" "$out/fill.exr"

# never lose work: an autosave of unsaved changes is recovered by the next
# session as the same model, still marked unsaved
printf 'load builtin:default\nselect root 2\ntwist 1.0\nrename left_fringe\nexpect modified 1\nautosave %s/state\n' "$out" > "$out/auto.script"
printf 'recover %s/state\nexpect modified 1\nsave %s/recovered.hairmodel\n' "$out" "$out" > "$out/recover.script"
if timeout 30 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/auto.script" >/dev/null 2>&1 &&
   cp "$out/state/recovery.hairmodel" "$out/autosaved.hairmodel" &&
   timeout 30 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/recover.script" >/dev/null 2>&1 &&
   cmp -s "$out/autosaved.hairmodel" "$out/recovered.hairmodel" && [ ! -e "$out/state/recovery.hairmodel" ] &&
   grep -q left_fringe "$out/recovered.hairmodel"; then
    ok "autosave is recovered by the next session (same model and cluster name; recovery file gone after saving)"
else
    bad "autosave is recovered by the next session"
fi

# fails_with NAME SCRIPT TEXT: running SCRIPT must fail, its output holding TEXT
fails_with() {
    if log=$(timeout 30 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$2" 2>&1); then
        bad "$1 (the run succeeded)"
    else
        case $log in *"$3"*) ok "$1" ;; *) bad "$1 (no '$3')"; printf '%s\n' "$log" | sed 's/^/    /' ;; esac
    fi
}
# a script error must fail the run, naming the line
printf 'load builtin:default\nselect root 999\n' > "$out/bad.script"
fails_with "a failing script command fails the run, naming its line" "$out/bad.script" "bad.script:2"
# a bad number must fail too, naming the line, the argument and its text,
# before the command changes anything
printf 'load builtin:default\nfalloff 2.5\nfalloff 3x\n' > "$out/badnum.script"
fails_with "a bad numeric argument fails the run, naming its line and text" "$out/badnum.script" \
    "badnum.script:3: script: 'falloff' argument 1 = '3x' is not a number"
# the gallery: every style loads and renders; an unknown one fails by name
printf 'load builtin:curly\nscreenshot %s/curly.png\nload builtin:ponytail\nload builtin:spikes\nload builtin:bangs\nload builtin:twists\nscreenshot %s/twists.png\n' "$out" "$out" > "$out/gallery.script"
if timeout 60 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/gallery.script" >/dev/null 2>&1 && [ -s "$out/curly.png" ] && [ -s "$out/twists.png" ]; then
    ok "every gallery style loads and renders (builtin:curly ... builtin:twists)"
else
    bad "gallery styles load"
fi
# scalp contours placed and reshaped by hand: moved, dragged (one undo step),
# drawn anew, the rectangle and lasso selections of the scalp panel
sed "s#OUT#$out#g" tests/demo/contour.script > "$out/contour.script"
if log=$(timeout 60 xvfb-run -a -s "-screen 0 1280x1024x24" "$demo" --script "$out/contour.script" --size 1200x900 2>&1) && [ -s "$out/tiling.png" ]; then
    ok "scalp contours drawn as a tiling, moved, dragged, drawn anew; rectangle and lasso picks (tests/demo/contour.script)"
else
    bad "scalp contour script"
    printf '%s\n' "$log" | tail -n 20 | sed 's/^/    /'
fi
printf 'new\nroot-outline 0.3 0.2 0.7 0.2 0.7 0.4 0.3 0.4\nselect root 0\ncontour 0 -0.25\n' > "$out/offscalp.script"
fails_with "a contour moved off the scalp is refused, naming the point" "$out/offscalp.script" "leaves the scalp"
# import as editable hair: strands of another tool (here a style's own,
# as cyHair) fitted a slice per frame; Cancel leaves the model as it was
# (byte-identical when saved); the fitted model is then edited, undone,
# coloured by fit error, saved and opened like any other (the curly style at
# 40 segments: fewer cannot draw its curls, and the strands are refused)
cat > "$out/fit.script" <<EOF
load builtin:curly
strands 1200 40
export $out/fit-input.hair
save $out/before-fit.hairmodel
fit-start $out/fit-input.hair 1 0 0
expect fitting 1
frames 2
screenshot-ui $out/fit-progress.png
fit-cancel
expect fitting 0
expect modified 0
save $out/after-cancel.hairmodel
fit $out/fit-input.hair 1 0 0
expect fitting 0
expect fitted 1200
expect modified 1
screenshot $out/fitted.png
fit-view strand
screenshot $out/fit-strand.png
fit-view leaf
screenshot $out/fit-leaf.png
save $out/fitted.hairmodel
select root 0
move 0 -4 0
screenshot $out/fit-moved.png
undo
save $out/fitted-undone.hairmodel
open $out/fitted.hairmodel
expect fitted 0
export $out/fitted.tfx
fit $out/fit-input.hair 1 0 0 1
expect fitted 1200
EOF
if log=$(timeout 300 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/fit.script" 2>&1); then
    ok "import as editable hair: fit across frames, cancel, fit, colour by error, move, undo, save, open, export"
else
    bad "import as editable hair session"
    printf '%s\n' "$log" | tail -n 20 | sed 's/^/    /'
fi
if cmp -s "$out/before-fit.hairmodel" "$out/after-cancel.hairmodel"; then ok "a cancelled fit leaves the model byte-identical"; else bad "a cancelled fit leaves the model byte-identical"; fi
if [ -s "$out/fitted.hairmodel" ] && cmp -s "$out/fitted.hairmodel" "$out/fitted-undone.hairmodel"; then
    ok "moving a fitted root cluster and undoing it gives the fitted model back byte for byte"
else
    bad "move + undo on the fitted model is byte-exact"
fi
if [ -s "$out/fit-moved.png" ] && ! cmp -s "$out/fitted.png" "$out/fit-moved.png"; then ok "moving a fitted root cluster changes the picture"; else bad "moving a fitted root cluster changes the picture"; fi
if [ -s "$out/fit-strand.png" ] && [ -s "$out/fit-leaf.png" ] && ! cmp -s "$out/fitted.png" "$out/fit-strand.png" &&
   ! cmp -s "$out/fit-strand.png" "$out/fit-leaf.png"; then
    ok "colour by fit error (per strand, per leaf) changes the picture"
else
    bad "colour by fit error changes the picture"
fi
# the fitted model has 16 control points: a fresh session (8) opens it in a
# context made for it, saves it byte-identical, and still builds the gallery
printf 'open %s/fitted.hairmodel\nexpect modified 0\nsave %s/reopened.hairmodel\nload builtin:default\nexpect clusters 1290\nopen %s/before-fit.hairmodel\n' \
    "$out" "$out" "$out" > "$out/fitopen.script"
if timeout 60 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/fitopen.script" >/dev/null 2>&1 && cmp -s "$out/fitted.hairmodel" "$out/reopened.hairmodel"; then
    ok "a fitted model with other control points opens in a new session, saves byte-identical"
else
    bad "a fitted model with other control points opens in a new session"
fi
if [ -s "$out/fitted.tfx" ] && [ -s "$out/fit-progress.png" ]; then ok "the fitted model exports (.tfx); the progress dialog renders"; else bad "fitted export / progress screenshot"; fi
printf 'fit %s/no-such-file.tfx\n' "$out" > "$out/fitbad.script"
fails_with "import as editable hair of a missing file fails, naming it" "$out/fitbad.script" "cannot read $out/no-such-file.tfx"
printf 'load builtin:curly\nexport %s/busy.hair\nfit-start %s/busy.hair 1 0 0\nselect root 0\nmove 0 1 0\n' "$out" "$out" > "$out/fitbusy.script"
fails_with "no edit while a fit runs (its model replaces this one)" "$out/fitbusy.script" "an import as editable hair is running"
printf 'load builtin:curly\nexport %s/busy.hair\nfit-start %s/busy.hair 1 0 0\ndensity 0.1 0 1 0.3 0.5 0.7 0.5 4\n' "$out" "$out" > "$out/fitbusy-density.script"
fails_with "no density stroke while a fit runs" "$out/fitbusy-density.script" "paint density: an import as editable hair is running"
printf 'load builtin:curly\nexport %s/busy.hair\nfit-start %s/busy.hair 1 0 0\nparting add 0.5 0.1 0.5 0.9\n' "$out" "$out" > "$out/fitbusy-parting.script"
fails_with "no parting drawn while a fit runs" "$out/fitbusy-parting.script" "parting: an import as editable hair is running"
printf 'not a strand file\n' > "$out/junk.tfx"
printf 'load builtin:default\nfit %s/junk.tfx\n' "$out" > "$out/fitjunk.script"
fails_with "import as editable hair of a file in no known format fails, naming it" "$out/fitjunk.script" "junk.tfx"
printf 'load builtin:perm\n' > "$out/nostyle.script"
fails_with "an unknown built-in style fails the run, naming the styles" "$out/nostyle.script" "no such built-in style (default, curly"
# the scalp panel's tools: a density stroke and a parting each change the
# picture and one undo restores it, the model bit for bit too
sed "s#OUT#$out#g" tests/demo/scalp.script > "$out/scalp.script"
if log=$(timeout 120 xvfb-run -a -s "-screen 0 1280x1024x24" "$demo" --size 1200x920 --script "$out/scalp.script" 2>&1); then
    ok "scalp session runs (density stroke, parting, undo, redo, moved point, save and open)"
else
    bad "scalp session runs"
    printf '%s\n' "$log" | tail -n 20 | sed 's/^/    /'
fi
shots "$out/scalp-head.exr" "$out/scalp-before.exr" "$out/scalp-density.exr" "$out/scalp-density-undo.exr" "the density stroke"
shots "$out/scalp-head.exr" "$out/scalp-before.exr" "$out/scalp-parting.exr" "$out/scalp-parting-undo.exr" "the parting"
for f in scalp-density-undo scalp-parting-undo; do
    if [ -s "$out/scalp-before.hairmodel" ] && cmp -s "$out/scalp-before.hairmodel" "$out/$f.hairmodel"; then
        ok "one undo restores the model bit for bit ($f)"
    else
        bad "one undo restores the model bit for bit ($f)"
    fi
done
if [ -s "$out/scalp-painted.hairmodel" ] && grep -q DENS "$out/scalp-painted.hairmodel" && grep -q PART "$out/scalp-painted.hairmodel"; then
    ok "the painted map and the parting are saved with the model"
else
    bad "the painted map and the parting are saved with the model"
fi
if [ -s "$out/scalp-panel.png" ]; then ok "the scalp panel draws the map and the parting (screenshot with the panels)"; else bad "the scalp panel draws"; fi
printf 'load builtin:default\nparting add 0.5 0.1 0.5 nan\n' > "$out/badparting.script"
fails_with "a bad parting point fails the run, naming its line and text" "$out/badparting.script" "badparting.script:2: script: 'parting' argument 5 = 'nan' is not a number"
printf 'load builtin:default\nparting add 0.5 0.1 0.5 1.5\n' > "$out/offscalp.script"
fails_with "a parting off the scalp is refused by the library, naming the point" "$out/offscalp.script" "uv[3] (point 1, v) = 1.5 must be finite and in [0, 1]"
printf 'load builtin:default\ndensity 0.1 2 1 0.5 0.5 0.5 0.5 1\n' > "$out/baddensity.script"
fails_with "a density stroke painting 2 is refused, naming the field" "$out/baddensity.script" "value = 2 must be in [0, 1]"
# brushes on the hair tree: a stroke of each tool from the script, one
# undo step each, bit for bit; a pen stroke in brush mode (tests/demo/brush.script)
sed "s#OUT#$out#g" tests/demo/brush.script > "$out/brush.script"
if log=$(timeout 120 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/brush.script" 2>&1); then
    ok "brush session runs (comb, length, cut, puff, a comb sliding roots, smooth, clump, frizz, a cut along a line, the pen in brush mode)"
else
    bad "brush session runs"
    printf '%s\n' "$log" | tail -n 20 | sed 's/^/    /'
fi
for t in comb length cut puff clump frizz; do
    shots "$out/brush-head.exr" "$out/brush-before.exr" "$out/brush-$t.exr" "$out/brush-before.exr" "the $t brush"
done
shots "$out/brush-head.exr" "$out/brush-kinked.exr" "$out/brush-smooth.exr" "$out/brush-smooth-undo.exr" "the smooth brush"
for t in comb length cut puff root clump frizz line pen; do
    if [ -s "$out/brush-before.hairmodel" ] && cmp -s "$out/brush-before.hairmodel" "$out/brush-$t-undo.hairmodel"; then
        ok "one undo after the $t stroke restores the model bit for bit"
    else
        bad "one undo after the $t stroke restores the model bit for bit"
    fi
done
if [ -s "$out/brush-kinked.hairmodel" ] && cmp -s "$out/brush-kinked.hairmodel" "$out/brush-smooth-undo.hairmodel"; then
    ok "one undo after the smooth stroke restores the model bit for bit"
else
    bad "one undo after the smooth stroke restores the model bit for bit"
fi
differ() { # NAME A B: two models that must not be the same
    if [ -s "$out/$2" ] && [ -s "$out/$3" ] && ! cmp -s "$out/$2" "$out/$3"; then ok "$1"; else bad "$1"; fi
}
differ "a cut along a line drawn in the view changes the model" brush-line.hairmodel brush-before.hairmodel
differ "the pen's stroke in brush mode changes the model" brush-pen.hairmodel brush-before.hairmodel
differ "a comb whose roots slide over the scalp changes the model" brush-root.hairmodel brush-before.hairmodel
differ "frizz is saved with the model" brush-frizz.hairmodel brush-before.hairmodel
printf 'load builtin:default\nbrush perm 0 40 1 10 10 20 20 4\n' > "$out/badbrush.script"
fails_with "an unknown brush tool fails the run, naming the tools" "$out/badbrush.script" "brush perm: no such tool (comb, length"
# symmetry: a comb stroke on one of two mirrored roots changes one side of
# the picture without symmetry and both with it; one undo each, bit for bit
# (tests/demo/symmetry.script)
sed "s#OUT#$out#g" tests/demo/symmetry.script > "$out/symmetry.script"
if log=$(timeout 120 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/symmetry.script" 2>&1); then
    ok "symmetry session runs (a stroke with symmetry off and on)"
else
    bad "symmetry session runs"
    printf '%s\n' "$log" | tail -5
fi
shots --halves "$out/sym-before.exr" "$out/sym-off.exr" left
shots --halves "$out/sym-before.exr" "$out/sym-on.exr" both
for t in off on; do
    if [ -s "$out/sym-before.hairmodel" ] && cmp -s "$out/sym-before.hairmodel" "$out/sym-$t-undo.hairmodel"; then
        ok "one undo after the stroke with symmetry $t restores the model bit for bit"
    else
        bad "one undo after the stroke with symmetry $t restores the model bit for bit"
    fi
done
differ "the mirrored stroke changes the model" sym-on.hairmodel sym-before.hairmodel
# 3D mice and pen tablets: recorded streams replayed (tests/demo/*.hid)
sed "s#OUT#$out#g" tests/demo/devices.script > "$out/devices.script"
if log=$(timeout 120 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/devices.script" 2>&1); then
    ok "device session runs (pen stroke, 3D-mouse twist, unplug mid-stroke, camera mode, settings)"
else
    bad "device session runs"
    printf '%s\n' "$log" | tail -n 20 | sed 's/^/    /'
fi
same_model() { # NAME FILE: FILE is the model before the device edits, bit for bit
    if [ -s "$out/dev-before.hairmodel" ] && cmp -s "$out/dev-before.hairmodel" "$2"; then ok "$1"; else bad "$1"; fi
}
same_model "one undo after the pen stroke restores the model bit for bit" "$out/dev-pen-undo.hairmodel"
same_model "one undo after the stroke without pressure scaling too" "$out/dev-pen-flat-undo.hairmodel"
same_model "one undo after the 3D-mouse twist restores the model bit for bit" "$out/dev-twist-undo.hairmodel"
same_model "two 3D-mouse gestures (each back to the centre) are two undo steps" "$out/dev-two-twists-undo.hairmodel"
same_model "a stroke cut off by unplugging is one undo step" "$out/dev-unplug-undo.hairmodel"
same_model "one undo after the stroke scaling the radius only too" "$out/dev-pen-radius-undo.hairmodel"
differ "pressure scales the pen's edit strength (strength only vs no scaling)" dev-pen-strength.hairmodel dev-pen-flat.hairmodel
differ "pressure scales the pen's edit radius (radius only vs no scaling)" dev-pen-radius.hairmodel dev-pen-flat.hairmodel
differ "strength and radius together edit otherwise than the strength alone" dev-pen.hairmodel dev-pen-strength.hairmodel
shots "$out/dev-head.exr" "$out/dev-before.exr" "$out/dev-pen.exr" "$out/dev-pen-undo.exr" "the pen stroke"
shots "$out/dev-head.exr" "$out/dev-before.exr" "$out/dev-twist.exr" "$out/dev-twist-undo.exr" "the 3D-mouse twist"
if [ -s "$out/dev-panel.png" ]; then ok "the Devices panel draws (screenshot with the panels)"; else bad "the Devices panel draws"; fi
if grep -q '^spacemouse.deadzone = 0.1 0.12$' "$out/preferences" 2>/dev/null && grep -q '^pen.curve = 0 0.3 0.7 1$' "$out/preferences"; then
    ok "device settings are saved to the preferences file"
else
    bad "device settings are saved to the preferences file"
fi
# a preferences file with another program's line and a bad one: the good
# lines load, the other line is kept on saving, the bad one is named
mkdir -p "$out/prefs-in" "$out/prefs-out"
printf 'sculpt.later_setting = 0.3\npen.position = tablet\nrender.alpha = 0.3\nwindow.geometry = 10 20 1100 700\nrender.fill = 1\nrender.fill_light = -0.5 0.25 0.5\nrender.fill_colour = 0.2 0.3 0.4\n' > "$out/prefs-in/preferences"
printf 'device prefs load %s/prefs-in\ndevice prefs save %s/prefs-out\n' "$out" "$out" > "$out/prefs.script"
if timeout 30 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/prefs.script" >/dev/null 2>&1 &&
   grep -q '^sculpt.later_setting = 0.3$' "$out/prefs-out/preferences" && grep -q '^pen.position = tablet$' "$out/prefs-out/preferences"; then
    ok "preferences: settings load, lines of other settings are kept"
else
    bad "preferences: settings load, lines of other settings are kept"
fi
# the demo's own: render settings, the window, the panels, read and written back
if grep -q '^render.alpha = 0.3$' "$out/prefs-out/preferences" && grep -q '^window.geometry = 10 20 1100 700$' "$out/prefs-out/preferences" &&
   grep -q '^render.path = buffers$' "$out/prefs-out/preferences" && grep -q '^lod.budget_ms = 100$' "$out/prefs-out/preferences" &&
   grep -q '^render.fill = 1$' "$out/prefs-out/preferences" && grep -q '^render.fill_light = -0.5 0.25 0.5$' "$out/prefs-out/preferences" &&
   grep -q '^render.fill_colour = 0.2 0.3 0.4$' "$out/prefs-out/preferences" && grep -q '^render.light_colour = 1 1 1$' "$out/prefs-out/preferences"; then
    ok "preferences: render settings (the fill light's too) and the window's place are read and written back"
else
    bad "preferences: render settings (the fill light's too) and the window's place are read and written back"
    sed 's/^/    /' "$out/prefs-out/preferences"
fi
printf 'spacemouse.gamma = 1.5\nspacemouse.gamma = 9\n' > "$out/prefs-in/preferences"
printf 'device prefs load %s/prefs-in\n' "$out" > "$out/badprefs.script"
fails_with "a bad preferences line is named by file, line and value" "$out/badprefs.script" \
    "prefs-in/preferences:2: spacemouse.gamma: '9' is not in 1..3"
printf 'render.alpha = 0.3\nrender.light = 0.5 0.5\n' > "$out/prefs-in/preferences"
fails_with "a bad render preference is named by file, line and value" "$out/badprefs.script" \
    "prefs-in/preferences:2: render.light: takes 3 values, the line has 2"
printf 'D: 0\nI: 3 046d c626\nE: 0.0 3 03 01 00\nD: 1\nE: 0.01 3 03 00 00\nD: 0\nE: 0.02 3 03 00 00\n' > "$out/multi.hid"
printf 'device spacemouse %s/multi.hid\ndevice expect reports 2\n' "$out" > "$out/multi.script"
if timeout 30 xvfb-run -a -s "-screen 0 800x600x24" "$demo" --script "$out/multi.script" >/dev/null 2>&1; then
    ok "a recording of several devices replays the first one's reports"
else
    bad "a recording of several devices replays the first one's reports"
fi
printf 'device pen tests/data/devices/no-such-stream.hid\n' > "$out/nostream.script"
fails_with "a missing recording fails the run, naming it" "$out/nostream.script" "device: cannot read tests/data/devices/no-such-stream.hid"
printf 'N: x\nE: 0.1 3 01 02\n' > "$out/broken.hid"
printf 'device spacemouse %s/broken.hid\n' "$out" > "$out/broken.script"
fails_with "a damaged recording fails the run, naming its line" "$out/broken.script" "line 2: E: the count says 3 bytes, the line holds 2"

# script_ok NAME SCRIPT [ARGS...]: tests/demo/SCRIPT (OUT replaced) runs to its end at 1280 x 800
script_ok() {
    name=$1 script=$2
    shift 2
    sed "s#OUT#$out#g" "tests/demo/$script" > "$out/$script"
    if log=$(timeout 240 xvfb-run -a -s "-screen 0 1920x1200x24" "$demo" --script "$out/$script" --size 1280x800 "$@" 2>&1); then
        ok "$name"
    else
        bad "$name"
        printf '%s\n' "$log" | tail -n 8 | sed 's/^/    /'
    fi
}
# same A B WHAT: compare-shots --same, added to the totals
same() { shots --same "$out/$1" "$out/$2" "$3"; }

# interactive at every size: a drag draws a strand prefix, the still view
# converges to the full model, whatever the drawing path
script_ok "level of detail: a drag draws fewer segments, the still view converges to the full model (tests/demo/lod.script)" lod.script
same full.exr lod-still.exr "the still view after a drag is the full model drawn whole"

# panels that fit: three sizes and a resize, every panel inside the window
script_ok "panels lie inside the window at 640x480, 1024x768, 1920x1080 and after a resize (tests/demo/layout.script)" layout.script
for size in 640x480 1024x768 1920x1080 640x480-brush; do
    if [ -s "$out/ui-$size.png" ]; then ok "wrote the window's picture at $size"; else bad "wrote the window's picture at $size"; fi
done

# the head: the scanned one at start, any OBJ with its scale and orientation
awk '$1 == "v" {printf "v %.3f %.3f %.3f\n", 10 * $2, -10 * $4, 10 * $3; next} {print}' assets/heads/lee_perry_smith.obj > "$out/lps-zup-mm.obj"
script_ok "the scanned head at start and from a z-up file in mm, the scalp fitted each time (tests/demo/head.script)" head.script
same head-asset.exr head-zup.exr "the head from a z-up file in mm, scaled and turned, is the scanned head"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n' > "$out/bad-head.obj"
printf 'head %s/bad-head.obj\n' "$out" > "$out/badhead.script"
fails_with "a bad head file fails, naming the file and its line" "$out/badhead.script" "bad-head.obj: hair_mesh_parse_obj: line 4: malformed face corner"

# the level of detail's choices against a simulated renderer
tally "$BUILD/demo/test-view-lod"

# no lost input, the real menus: xdotool drives the window
if command -v xdotool >/dev/null 2>&1; then
    tally timeout 400 xvfb-run -a -s "-screen 0 1920x1200x24" sh tests/demo/window-test.sh "$BUILD"
    skipped=0
else
    echo "SKIP the window through xdotool: xdotool is not installed (make deps installs it)"
    skipped=1
fi
echo "demo: $passed passed, $failed failed, ${skipped:-0} skipped"
[ "$failed" -eq 0 ]
