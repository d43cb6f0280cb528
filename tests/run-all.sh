#!/bin/sh
# Runs the test groups named on the command line (default: all of them) and
# prints the total as the closing line "N passed, N failed, N skipped". Each
# suite prints its own closing line. Groups:
#   library   header, symbol, table and layer checks, the example, TSan,
#             the strands' bits across compilers, the bench as a tool,
#             the picture mutations, the C tests, the C tests under
#             ASan+UBSan
#   tools     the hair tool's file commands, on hair made by others too,
#             and its unit tests
#   bindings  pytest on bindings/python
#   install   make install into a staging directory, then pkg-config
#   demo      the sculpting demo under Xvfb, its device layer's tests and
#             fuzz slices, the engine example headless and under Xvfb
# `make check` runs library, tools and bindings; `make test-core` adds
# install; `make test-demo` runs demo; `make test` runs them all.
# A test whose inputs are absent (../shared/data, Xvfb, pytest) is skipped,
# never passed; with HAIR_TEST_NO_SKIP=1 (CI) every skip is a failure.
BUILD=${BUILD:-build}
CC=${CC:-cc}
CXX=${CXX:-c++}
PYTHON=${PYTHON:-python3}
# the shared data, where the C tests look for it (tests/support.c)
if [ -n "${HAIR_DATA_DIR:-}" ]; then DATA=$HAIR_DATA_DIR
elif [ -d ../shared/data ]; then DATA=../shared/data
else DATA=../../shared/data; fi
passed=0
failed=0
skipped=0
case ${HAIR_TEST_NO_SKIP:-0} in 0 | "") no_skip=0 ;; *) no_skip=1 ;; esac
[ $# -gt 0 ] || set -- library tools bindings install demo

# add NAME P F S: adds a suite's counts; under HAIR_TEST_NO_SKIP its skips
# are failures
add() {
    passed=$((passed + $2))
    failed=$((failed + $3))
    if [ "$4" -gt 0 ] && [ $no_skip = 1 ]; then
        echo "FAIL $1: $4 skipped, and HAIR_TEST_NO_SKIP is set (nothing may skip here)"
        failed=$((failed + $4))
    else
        skipped=$((skipped + $4))
    fi
}

# count NAME OUTPUT RC: adds the "N passed, N failed[, N skipped]" of a
# suite's last such line; none, or a failing exit status with nothing
# failed, counts as one failure
count() {
    line=$(printf '%s\n' "$2" | grep -E '\b[0-9]+ passed, [0-9]+ failed' | tail -n 1)
    p=$(printf '%s\n' "$line" | sed -n 's/.*\b\([0-9][0-9]*\) passed.*/\1/p')
    f=$(printf '%s\n' "$line" | sed -n 's/.*\b\([0-9][0-9]*\) failed.*/\1/p')
    s=$(printf '%s\n' "$line" | sed -n 's/.*\b\([0-9][0-9]*\) skipped.*/\1/p')
    if [ -z "$p" ]; then p=0; f=1; fi
    s=${s:-0}
    if [ "$3" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
    add "$1" "$p" "$f" "$s"
}

# count_pytest OUTPUT RC: adds pytest's closing summary ("3 failed, 80
# passed, 2 skipped in 1.2s"; errors count as failures); no summary, or a
# failing exit status with nothing failed, counts as one failure
count_pytest() {
    last=$(printf '%s\n' "$1" | grep -E '[0-9]+ (passed|failed|skipped|errors?)\b' | tail -n 1)
    p=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) passed.*/\1/p')
    f=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) failed.*/\1/p')
    e=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) errors\{0,1\}\b.*/\1/p')
    s=$(printf '%s\n' "$last" | sed -n 's/.*\b\([0-9][0-9]*\) skipped.*/\1/p')
    p=${p:-0}
    s=${s:-0}
    f=$((${f:-0} + ${e:-0}))
    if [ -z "$last" ] || { [ "$2" -ne 0 ] && [ "$f" -eq 0 ]; }; then f=$((f + 1)); fi
    add "Python tests" "$p" "$f" "$s"
}

# check NAME COMMAND...: a shell-level test that passes when COMMAND
# succeeds and is skipped when it exits with 77 (its output says why)
check() {
    name=$1
    shift
    out=$("$@" 2>&1)
    rc=$?
    if [ $rc -eq 0 ]; then
        add "$name" 1 0 0
    elif [ $rc -eq 77 ]; then
        echo "SKIP $name: $(printf '%s\n' "$out" | tail -n 1)"
        add "$name" 0 0 1
    else
        echo "FAIL $name"
        printf '%s\n' "$out" | sed 's/^/    /'
        add "$name" 0 1 0
    fi
}

# suite NAME COMMAND...: runs a program that prints its own closing line
suite() {
    name=$1
    shift
    out=$("$@" 2>&1)
    rc=$?
    printf '%s\n' "$out"
    count "$name" "$out" $rc
}

# asan_suite NAME PROGRAM: a suite built with ASan+UBSan, leaks reported;
# the indented lines of a sanitizer's report stay out of the log
asan_suite() {
    out=$(ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 "$2" 2>&1)
    rc=$?
    printf '%s\n' "$out" | grep -v '^  '
    count "$1" "$out" $rc
}

for group in "$@"; do
    case $group in
    library)
        echo "== library checks"
        check "header compiles as C++" $CXX -std=c++11 -Wall -Wextra -pedantic -Werror -fsyntax-only -x c++ -Ilibhair/include tests/header_cxx.cpp
        check "header compiles alone as C99" $CC -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only -x c libhair/include/hair/hair.h
        check "libhair.a calls no allocator, stdio or libm" sh tests/check-symbols.sh "$BUILD/libhair.a"
        check "libhair.so exports only hair_ symbols" sh tests/check-exports.sh "$BUILD/libhair.so"
        check "trig tables are current" sh tests/check-tables.sh "$BUILD" "$CC"
        check "libhair/src follows the layers of docs/architecture.md" sh tests/check-layers.sh "$BUILD"
        check "example program runs" "$BUILD/example-basic"
        check "drag steps updated on 4 threads: race-free (TSan), equal to 1 thread" "$BUILD/tsan/update-threads"
        check "strands are the same bits with gcc, clang and scalar vector lanes" sh tests/check-compilers.sh "$BUILD" "$CC"
        check "hair-bench: cases, JSON lines with same-run references, errors" sh tests/check-bench.sh "$BUILD" "$PYTHON"
        check "a preview's tiles drawn on 4 threads: race-free (TSan), equal to 1 thread" "$BUILD/tsan/raster-tiles"
        # the render test's pictures against a broken renderer (one line
        # each, with the difference it made): passes when every mutant fails
        if out=$(sh tests/check-picture-mutations.sh "$BUILD" "$CC" 2>&1); then
            add "picture mutations" 1 0 0
            printf '%s\n' "$out" | grep -v 'passed,' | sed 's/^ok   /  picture mutation: /'
        else
            echo "FAIL the render pictures catch no shadows, -20% diffuse, 2x kappa, half the strands, the old specular sign"
            printf '%s\n' "$out" | sed 's/^/    /'
            add "picture mutations" 0 1 0
        fi
        echo "== C tests"
        suite "C tests" "$BUILD/hair-tests"
        echo "== C tests under ASan+UBSan"
        asan_suite "C tests under ASan+UBSan" "$BUILD/asan/hair-tests"
        ;;
    tools)
        echo "== tool checks"
        check "hair export/info/validate on its own files" sh tests/check-tool-files.sh "$BUILD/hair"
        check "hair info/validate on hair made by others (shared data)" sh tests/check-tool-data.sh "$BUILD/hair" "$DATA"
        check "hair fit: strands to a model file, its report, picture and CSV" sh tests/check-tool-fit.sh "$BUILD/hair" "$DATA"
        echo "== tool tests"
        suite "tool tests" "$BUILD/tools-tests" "$BUILD/hair"
        ;;
    bindings)
        echo "== Python tests (bindings/python)"
        if ! "$PYTHON" -c "import numpy, pytest" 2>/dev/null; then
            echo "SKIP Python tests: $PYTHON has no numpy or pytest (make pydeps installs them)"
            add "Python tests" 0 0 1
            continue
        fi
        lib=$(cd "$BUILD" && pwd)/libhair.so
        out=$(LIBHAIR_LIBRARY="$lib" PYTHONDONTWRITEBYTECODE=1 "$PYTHON" -m pytest -q -rs bindings/python/tests 2>&1)
        rc=$?
        printf '%s\n' "$out"
        count_pytest "$out" $rc
        ;;
    install)
        echo "== install"
        check "make install + pkg-config (hair.pc follows PREFIX)" sh tests/check-install.sh "$BUILD" "$CC"
        ;;
    demo)
        echo "== demo (Xvfb, software GL)"
        suite "demo" sh tests/demo/run-demo-test.sh "$BUILD"
        echo "== engine example (headless, and Xvfb)"
        suite "engine example" sh tests/demo/run-engine-test.sh "$BUILD" "$PYTHON"
        # the demo's device layer (demo/devices): fixtures replayed,
        # malformed reports, settings; a bounded slice of each device fuzz target
        echo "== device tests"
        suite "device tests" "$BUILD/device-tests"
        echo "== device tests under ASan+UBSan"
        asan_suite "device tests under ASan+UBSan" "$BUILD/asan/device-tests"
        echo "== device fuzz targets: their seeds and 20,000 fixed mutations each, under ASan+UBSan"
        for slice in "$BUILD"/fuzz-slice/fuzz_*; do
            [ -x "$slice" ] || continue
            check "fuzz slice ${slice##*/fuzz_}" "$slice" "tests/fuzz/corpus/${slice##*/fuzz_}" 20000
        done
        ;;
    *)
        echo "run-all.sh: unknown group '$group' (library, tools, bindings, install, demo)"
        failed=$((failed + 1))
        ;;
    esac
done

echo "total: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
