#!/bin/sh
# Runs every test suite of `make test` and prints the total as the closing
# line "N passed, N failed". Each suite prints its own "N passed, N failed".
BUILD=${BUILD:-build}
CC=${CC:-cc}
CXX=${CXX:-c++}
PYTHON=${PYTHON:-python3}
passed=0
failed=0

# count LINE: adds the "N passed, N failed" of a suite's last such line
count() {
    p=$(printf '%s\n' "$1" | sed -n 's/.*\b\([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1/p' | tail -n 1)
    f=$(printf '%s\n' "$1" | sed -n 's/.*\b\([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\2/p' | tail -n 1)
    if [ -z "$p" ]; then p=0; f=1; fi
    passed=$((passed + p))
    failed=$((failed + f))
}

# count_pytest OUTPUT RC: adds pytest's closing summary ("3 failed, 80 passed,
# 2 skipped in 1.2s"; errors count as failures); no summary, or a failing exit
# status with nothing failed, counts as one failure
count_pytest() {
    last=$(printf '%s\n' "$1" | grep -E '[0-9]+ (passed|failed|errors?)\b' | tail -n 1)
    p=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) passed.*/\1/p')
    f=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) failed.*/\1/p')
    e=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) errors\{0,1\}\b.*/\1/p')
    p=${p:-0}
    f=$((${f:-0} + ${e:-0}))
    if [ -z "$last" ] || { [ "$2" -ne 0 ] && [ "$f" -eq 0 ]; }; then f=$((f + 1)); fi
    passed=$((passed + p))
    failed=$((failed + f))
}

# check NAME COMMAND...: a shell-level test that passes when COMMAND succeeds
check() {
    name=$1
    shift
    if out=$("$@" 2>&1); then
        passed=$((passed + 1))
    else
        failed=$((failed + 1))
        echo "FAIL $name"
        printf '%s\n' "$out" | sed 's/^/    /'
    fi
}

echo "== checks"
check "header compiles as C++" $CXX -std=c++11 -Wall -Wextra -pedantic -Werror -fsyntax-only -x c++ -Ilibhair/include tests/header_cxx.cpp
check "header compiles alone as C99" $CC -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only -x c libhair/include/hair/hair.h
check "libhair.a calls no allocator, stdio or libm" sh tests/check-symbols.sh "$BUILD/libhair.a"
check "libhair.so exports only hair_ symbols" sh tests/check-exports.sh "$BUILD/libhair.so"
check "trig tables are current" sh tests/check-tables.sh "$BUILD" "$CC"
check "libhair/src follows the layers of docs/architecture.md" sh tests/check-layers.sh "$BUILD"
check "example program runs" "$BUILD/example-basic"
check "drag steps updated on 4 threads: race-free (TSan), equal to 1 thread" "$BUILD/tsan/update-threads"
check "make install + pkg-config" sh tests/check-install.sh "$BUILD" "$CC"
check "hair export/info/validate on model and strand files" sh tests/check-tool-files.sh "$BUILD/hair" ../shared/data
echo "checks: $passed passed, $failed failed"

echo "== tool tests"
out=$("$BUILD/tools-tests" "$BUILD/hair" 2>&1); rc=$?
printf '%s\n' "$out"
count "$out"
[ $rc -eq 0 ] || [ "$f" != 0 ] || failed=$((failed + 1))

# the sculpting demo, headless under Xvfb
echo "== demo (Xvfb, software GL)"
out=$(sh tests/demo/run-demo-test.sh "$BUILD" 2>&1); rc=$?
printf '%s\n' "$out"
count "$out"
[ $rc -eq 0 ] || [ "$f" != 0 ] || failed=$((failed + 1))

echo "== C tests"
out=$("$BUILD/hair-tests" 2>&1); rc=$?
printf '%s\n' "$out"
count "$out"
[ $rc -eq 0 ] || [ "$f" != 0 ] || failed=$((failed + 1))

echo "== C tests under ASan+UBSan"
out=$(ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 "$BUILD/asan/hair-tests" 2>&1); rc=$?
printf '%s\n' "$out" | grep -v '^  '
count "$out"
[ $rc -eq 0 ] || [ "$f" != 0 ] || failed=$((failed + 1))

echo "== Python tests (bindings/python)"
lib=$(cd "$BUILD" && pwd)/libhair.so
out=$(LIBHAIR_LIBRARY="$lib" PYTHONDONTWRITEBYTECODE=1 "$PYTHON" -m pytest -q -rs bindings/python/tests 2>&1); rc=$?
printf '%s\n' "$out"
count_pytest "$out" $rc

echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
