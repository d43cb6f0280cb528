#!/bin/sh
# libhair/src/trig_tables.inc is what tools/gen/gen_trig_tables.c prints.
BUILD=${1:-build}
CC=${2:-cc}
mkdir -p "$BUILD"
$CC -O2 -o "$BUILD/gen-trig-tables" tools/gen/gen_trig_tables.c -lm || exit 1
"$BUILD/gen-trig-tables" > "$BUILD/trig_tables.inc" || exit 1
cmp -s "$BUILD/trig_tables.inc" libhair/src/trig_tables.inc || { echo "run make tables"; exit 1; }
