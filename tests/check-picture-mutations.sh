#!/bin/sh
# Shows that the render test's pictures (tests/render_pictures.c against
# tests/data/render) catch wrong pictures: each mutation below breaks one
# line of libhair/src on purpose, builds the picture probe
# (tests/gen_render_references.c --check) against the broken object and the
# rest of the library, and must see a picture fail. The same build of the
# line unbroken must pass first, so a failure is the mutation's.
#
#   sh tests/check-picture-mutations.sh BUILD CC
#
# LIB_CFLAGS (from the Makefile) are the library's flags; a mutation whose
# line is no longer in its file fails the check, naming it, so the check
# cannot quietly stop testing anything. Prints one line per mutation with
# the largest RMS it made, then "N passed, N failed".
BUILD=${1:-build}
CC=${2:-cc}
CFLAGS=${LIB_CFLAGS:--std=c99 -O3 -ffp-contract=off -fno-math-errno -Ilibhair/include}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

# probe NAME FILE [SED]: the picture check of a library whose FILE went
# through SED; prints the check's output, returns its exit status (2 when
# the probe could not be built or the mutation did not apply)
probe() {
    name=$1 file=$2 expr=$3
    mkdir -p "$tmp/$name"
    if [ -n "$expr" ]; then
        sed "$expr" "libhair/src/$file" > "$tmp/$name/$file"
        if cmp -s "libhair/src/$file" "$tmp/$name/$file"; then
            echo "the mutation '$expr' no longer applies to libhair/src/$file"
            return 2
        fi
    else
        cp "libhair/src/$file" "$tmp/$name/$file"
    fi
    objs=$(ls "$BUILD"/obj/*.o | grep -v "/${file%.c}\.o$")
    # shellcheck disable=SC2086 # CFLAGS and objs are word lists
    $CC $CFLAGS -Ilibhair/src -c "$tmp/$name/$file" -o "$tmp/$name/${file%.c}.o" &&
        $CC -std=c99 -O2 -Ilibhair/include -Itests -o "$tmp/$name/probe" tests/gen_render_references.c tests/render_pictures.c \
            "$tmp/$name/${file%.c}.o" $objs -lm || return 2
    "$tmp/$name/probe" --check tests/data/render
}

# largest RMS in a check's output
largest() {
    printf '%s\n' "$1" | sed -n 's/.*RMS \([0-9.]*\),.*/\1/p' | sort -g | tail -n 1
}

# mutation NAME FILE SED: the probe must fail, and not for want of building
mutation() {
    out=$(probe "$1" "$2" "$3" 2>&1)
    rc=$?
    if [ $rc -eq 1 ]; then
        passed=$((passed + 1))
        echo "ok   $1 fails the picture test (largest RMS $(largest "$out"))"
        [ -n "${VERBOSE:-}" ] && printf "%s\n" "$out" | sed "s/^/    /"
    else
        failed=$((failed + 1))
        echo "FAIL $1 is not caught by the picture test"
        printf '%s\n' "$out" | sed 's/^/    /'
    fi
}

out=$(probe unbroken shade.c "" 2>&1)
if [ $? -eq 0 ]; then
    passed=$((passed + 1))
    echo "ok   the probe, built as the mutants are, passes (largest RMS $(largest "$out"))"
else
    failed=$((failed + 1))
    echo "FAIL the probe fails without a mutation"
    printf '%s\n' "$out" | sed 's/^/    /'
fi
mutation "no shadows" preview.c 's|sd.lights\[i\].transmittance = lights.light\[i\].shadow ? l->transmittance\[i\] : 0;|sd.lights[i].transmittance = 0;|'
mutation "diffuse -20%" shade.c 's|dif\[j\] = kd \* sl \* tr\[j\];|dif[j] = 0.8f * kd * sl * tr[j];|'
mutation "kappa x 2" shadow.c 's|hair_expf_neg(s->desc.kappa \*|hair_expf_neg(2.0f * s->desc.kappa *|'
mutation "half the strands" order.c 's|return !lod \|\| !lod->max_strands \|\| ctx->out_sample\[strand\] < lod->max_strands;|return (strand \& 1) == 0 \&\& (!lod \|\| !lod->max_strands \|\| ctx->out_sample[strand] < lod->max_strands);|'
mutation "specular sign (the retro-reflective sum)" shade.c 's|m = sl \* se - cl \* ce;|m = sl * se + cl * ce;|'
echo "picture mutations: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
