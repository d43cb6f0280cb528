#!/bin/sh
# `hair fit` end to end: strands exported from the built-in model fitted
# back into a model file (which validates and renders), the error report
# printed, the picture and the per-strand CSV written; a damaged input
# refused with its fault and no output left behind.
set -e
hair=${1:-build/hair}
data=${2:-../shared/data}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$hair" export builtin:default "$dir/s.hair" --strands 1500 --segments 15 > /dev/null
"$hair" fit "$dir/s.hair" -o "$dir/f.hairmodel" --picture "$dir/f.png" --report "$dir/f.csv" > "$dir/out"
grep -q "^strands: 1500 fitted of 1500" "$dir/out"
grep -q "^  mean .* cm (.*% of the mean strand length" "$dir/out"
grep -q "^per root cluster:" "$dir/out"
"$hair" validate "$dir/f.hairmodel" | grep -q "valid libhair model (1500 strands"
test "$(wc -l < "$dir/f.csv")" -eq 1501
head -c 8 "$dir/f.png" | od -An -c | grep -q "P   N   G"
"$hair" render "$dir/f.hairmodel" -o "$dir/r.png" --size 64x64 > /dev/null
# a damaged input: exit status 1, the fault named, nothing written
head -c 3000 "$dir/s.hair" > "$dir/cut.hair"
if "$hair" fit "$dir/cut.hair" -o "$dir/g.hairmodel" 2> "$dir/err"; then exit 1; fi
grep -q "truncated" "$dir/err"
test ! -e "$dir/g.hairmodel"
# USC-HairSalon .data (a fixture written from the documented layout)
"$hair" info tests/fuzz/corpus/usc/ten-by-100.data | grep -q "^format: USC-HairSalon .data"
"$hair" fit tests/fuzz/corpus/usc/ten-by-100.data -o "$dir/u.hairmodel" | grep -q "^strands: 10 fitted of 10"
"$hair" validate "$dir/u.hairmodel" > /dev/null
# bad options
if "$hair" fit "$dir/s.hair" -o "$dir/g.hairmodel" --control-points 30 > /dev/null 2>&1; then exit 1; fi
if "$hair" fit "$dir/s.hair" > /dev/null 2>&1; then exit 1; fi
# hair made by others
if [ -d "$data/tressfx_ponytail" ]; then
    "$hair" fit "$data/tressfx_ponytail/tail.tfx" -o "$dir/t.hairmodel" | grep -q "one leaf per"
else
    echo "no shared data at $data: the ponytail's tail not fitted"
fi
exit 0
