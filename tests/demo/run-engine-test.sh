#!/bin/sh
# The engine example (examples/engine): headless frames (no window, as CI
# runs it) with the runtime context's size, the edits regenerating only
# their strands and the level of detail following the camera; a model file
# made by the hair tool, beside the same strands as .tfx; bad input; and,
# under Xvfb, a few frames in an OpenGL 3.3 core window with a screenshot.
# Usage: run-engine-test.sh BUILD_DIR [PYTHON]. Prints "N passed, N failed,
# N skipped".
BUILD=${1:-build}
PYTHON=${2:-python3}
engine="$BUILD/hair-engine"
tool="$BUILD/hair"
passed=0
failed=0
skipped=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

if "$engine" --headless 200 > "$out/headless.json" 2> "$out/headless.err"; then
    ok "200 headless frames of the built-in style"
else
    bad "200 headless frames of the built-in style"
    sed 's/^/    /' "$out/headless.err"
fi
if "$PYTHON" - "$out/headless.json" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
load = [r for r in lines if r["engine"] == "load"][0]
frames = [r for r in lines if r["engine"] == "frame"]
assert load["strands"] == 10000 and load["vertices_per_strand"] == 41, load
# the runtime context: at most 12 MB, of which the strand buffer is 4.92 MB
assert load["context_bytes"] <= 12000000 and load["strand_bytes"] == 4920000, load
assert load["context_bytes"] < load["default_context_bytes"] / 3, load
assert 1500000 < load["file_bytes"] < 2000000, load
assert len(frames) == 200
made = [r["strands_made"] for r in frames if r["strands_made"]]
# gusts at frames 30, 120 and their release at 75, 165: only their strands
assert len(made) == 4 and all(0 < m < 10000 for m in made), made
lods = [(r["lod_strands"], r["lod_step"]) for r in frames]
assert lods[0] == (10000, 1) and lods[-1][0] < 5000 and lods[-1][1] == 2, (lods[0], lods[-1])
assert all(a[0] >= b[0] for a, b in zip(lods, lods[1:])), "the camera recedes: the strand count only falls"
PY
then ok "runtime context <= 12 MB, gusts regenerate only their strands, LOD follows the camera"; else bad "runtime context, gusts and LOD"; fi

if "$tool" export builtin:curly "$out/curly.hairmodel" > /dev/null 2>&1 && "$tool" export "$out/curly.hairmodel" "$out/curly.tfx" > /dev/null 2>&1 &&
    "$engine" "$out/curly.hairmodel" --headless 3 --tfx "$out/curly.tfx" > "$out/file.json" 2> "$out/file.err" &&
    "$PYTHON" - "$out/file.json" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
tfx = [r for r in lines if r["engine"] == "tfx"][0]
load = [r for r in lines if r["engine"] == "load"][0]
assert tfx["strands"] == load["strands"] == 10000, (tfx, load)
assert tfx["file_bytes"] > 4 * load["file_bytes"], (tfx, load)
assert load["time_to_strands_ms"] > 0 and tfx["time_to_strands_ms"] > 0
PY
then ok "a model file made by the hair tool, beside its strands as .tfx"; else bad "a model file beside .tfx"; sed 's/^/    /' "$out/file.err"; fi

printf 'not a model' > "$out/junk.hairmodel"
if "$engine" "$out/junk.hairmodel" --headless 1 > /dev/null 2> "$out/junk.err"; then bad "a bad model file is refused"
elif grep -q "junk.hairmodel" "$out/junk.err"; then ok "a bad model file is refused, named"; else bad "a bad model file: no message naming it"; fi
if "$engine" "$out/none.hairmodel" --headless 1 > /dev/null 2> "$out/none.err"; then bad "a missing file is refused"
elif grep -q "cannot read" "$out/none.err"; then ok "a missing file is refused"; else bad "a missing file: no message"; fi
"$engine" --headless 0 > /dev/null 2>&1
if [ $? -eq 2 ]; then ok "--headless 0 is a usage error"; else bad "--headless 0 is a usage error"; fi

if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "SKIP engine window: xvfb-run is not installed (make deps installs xvfb)"
    skipped=$((skipped + 1))
elif timeout 120 xvfb-run -a -s "-screen 0 640x480x24" "$engine" --frames 3 --size 320x240 --screenshot "$out/engine.png" > "$out/gl.json" 2> "$out/gl.err" &&
    grep -q '"engine":"gl".*Core Profile' "$out/gl.json" && [ "$(wc -c < "$out/engine.png")" -gt 5000 ]; then
    ok "3 frames in an OpenGL 3.3 core window (Xvfb), screenshot written"
else
    bad "3 frames in an OpenGL 3.3 core window (Xvfb)"
    sed 's/^/    /' "$out/gl.err" | tail -n 5
fi
echo "engine: $passed passed, $failed failed, $skipped skipped"
