#!/bin/sh
# The hair tool's file commands end to end: export of the built-in model
# in every format, info and validate on what it wrote and on damaged
# files, and that a failed export leaves the previous file in place. Hair
# made by others is tests/check-tool-data.sh.
set -e
hair=${1:-build/hair}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$hair" export builtin:default "$dir/m.hairmodel" > /dev/null
"$hair" validate "$dir/m.hairmodel" | grep -q "valid libhair model (10000 strands, 410000 points)"
"$hair" info "$dir/m.hairmodel" | grep -q "^format: libhair model, version 1"
for ext in hair usda tfx obj; do
    "$hair" export "$dir/m.hairmodel" "$dir/s.$ext" --strands 3000 --segments 12 > /dev/null
    test -s "$dir/s.$ext"
done
"$hair" info "$dir/s.hair" | grep -q "^points: .* (13 to 13 per strand)"
"$hair" info "$dir/s.tfx" | grep -q "^format: TressFX 4.0 (binary)"
"$hair" info "$dir/s.tfx" | grep -q "^points: .* (16 to 16 per strand)"
grep -q "^l 1 2 3 4 5 6 7 8 9 10 11 12 13$" "$dir/s.obj"
# the model exported again from its file is the same file
"$hair" export "$dir/m.hairmodel" "$dir/m2.hairmodel" > /dev/null
cmp "$dir/m.hairmodel" "$dir/m2.hairmodel"
# damaged files: exit status 1 and the fault with its offset
head -c 1000 "$dir/m.hairmodel" > "$dir/cut.hairmodel"
if "$hair" validate "$dir/cut.hairmodel" 2> "$dir/err"; then exit 1; fi
grep -q "offset .*truncated" "$dir/err"
head -c 5000 "$dir/s.hair" > "$dir/cut.hair"
if "$hair" validate "$dir/cut.hair" 2> "$dir/err"; then exit 1; fi
grep -q "truncated" "$dir/err"
# a failed export keeps the last good file
cp "$dir/s.hair" "$dir/keep.hair"
if "$hair" export "$dir/cut.hairmodel" "$dir/s.hair" 2> /dev/null; then exit 1; fi
cmp "$dir/s.hair" "$dir/keep.hair"
ls "$dir" | grep -q tmp && exit 1
exit 0
