#!/bin/sh
# check-compilers.sh BUILD CC: libhair's strands are the same bits whatever
# compiles it. Builds the library sources again with clang (or gcc, when CC
# is clang) and with HAIR_V4_SCALAR (the 4-float vectors of v4.h as plain
# structs), each with the Makefile's optimisation and floating-point flags
# (LIB_FLAGS in the environment, as tests/run-all.sh gets it from make),
# and compares the strand hashes of tests/compilers/strand_hashes.c over
# every style of the gallery, two skeleton sizes and a drag step.
# Exits 77 (skip) when the other compiler is missing.
set -u
BUILD=${1:-build}
CC=${2:-cc}
OUT=$BUILD/compilers
FLAGS="-std=c99 ${LIB_FLAGS:--O3 -ffp-contract=off -fno-math-errno -fno-trapping-math} -Ilibhair/include"
if "$CC" --version 2>/dev/null | grep -qi clang; then OTHER=gcc; else OTHER=clang; fi
if ! command -v "$OTHER" >/dev/null 2>&1; then
    echo "check-compilers: $OTHER is not installed (make deps installs it)"
    exit 77
fi
mkdir -p "$OUT" || exit 1
hashes() { # NAME COMPILER EXTRA-FLAGS
    "$2" $FLAGS $3 -o "$OUT/strand-hashes-$1" tests/compilers/strand_hashes.c libhair/src/*.c -lm || return 1
    "$OUT/strand-hashes-$1" > "$OUT/$1.txt" || return 1
}
hashes default "$CC" "" || { echo "check-compilers: the $CC build failed"; exit 1; }
hashes "$OTHER" "$OTHER" "" || { echo "check-compilers: the $OTHER build failed"; exit 1; }
hashes scalar "$CC" "-DHAIR_V4_SCALAR" || { echo "check-compilers: the HAIR_V4_SCALAR build failed"; exit 1; }
status=0
for other in "$OTHER" scalar; do
    if ! diff "$OUT/default.txt" "$OUT/$other.txt" > "$OUT/$other.diff"; then
        echo "check-compilers: the strands of the $other build differ from the $CC build's:"
        cat "$OUT/$other.diff"
        status=1
    fi
done
[ $status = 0 ] && echo "check-compilers: $(wc -l < "$OUT/default.txt") strand buffers identical with $CC, $OTHER and HAIR_V4_SCALAR"
exit $status
