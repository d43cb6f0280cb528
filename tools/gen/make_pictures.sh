#!/bin/sh
# Writes the README's pictures into DIR, all drawn by `hair render` (the
# software preview, paper §6: opacity shadow maps, Kajiya-Kay shading,
# antialiased lines in visibility order over the built-in head):
#
#   style-NAME.png               every style of the gallery (`hair styles`),
#                                front and back
#   figure1-stepN.png            the paper's Figure 1, steps 1 to 4, scripted
#                                by bindings/python/examples/figure1.py, the
#                                clusters each step changed in copper
#   ponytail-before.png          the ponytail swung by its temporary binding
#   ponytail-after.png           (bindings/python/examples/ponytail_edit.py)
#   shadows-on.png, shadows-off.png   the default style with and without its
#                                opacity shadow maps
#   lights-key-fill.png          the default style under a key and a fill light
#
#   sh tools/gen/make_pictures.sh BUILD DIR     (make pictures: BUILD=build,
#                                               DIR=docs/images)
#
# Needs BUILD/hair and BUILD/libhair.so (for the two Python scripts, with
# numpy). The pictures are deterministic: the bindings' test_pictures.py
# makes them again and compares them with the ones checked in.
set -eu
BUILD=${1:-build}
DIR=${2:-docs/images}
PYTHON=${PYTHON:-python3}
hair="$BUILD/hair"
size=200x200
# far enough back for the longest hair of a style (the braid's), whole
whole="--eye 30,0,58 --target 0,-7,0 --fov 40"
# Figure 1 straight from the front and the back, as the paper's pictures,
# the back's hair (nearer the eye there) whole too
straight="--eye 0,-4,70 --target 0,-18,0 --fov 56"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$DIR"
# shellcheck disable=SC2086 # $whole and $straight are option lists
render() { # OUT MODEL [OPTIONS...]: quiet unless it fails
    out=$1
    shift
    "$hair" render "$@" -o "$DIR/$out" > "$tmp/log" || { cat "$tmp/log"; exit 1; }
    echo "  $DIR/$out"
}
for style in $("$hair" styles); do
    render "style-$style.png" "builtin:$style" --size $size --front-back $whole
done
export LIBHAIR_LIBRARY="$(cd "$BUILD" && pwd)/libhair.so"
"$PYTHON" bindings/python/examples/figure1.py --out "$tmp" --models > "$tmp/figure1.log"
for step in 1 2 3 4; do
    render "figure1-step$step.png" "$tmp/figure1_step$step.hairmodel" --size $size --front-back $straight
done
"$PYTHON" bindings/python/examples/ponytail_edit.py --out "$tmp" > "$tmp/ponytail.log"
render ponytail-before.png "$tmp/ponytail_before.hairmodel" --size $size --front-back
render ponytail-after.png "$tmp/ponytail_after.hairmodel" --size $size --front-back
render shadows-on.png builtin:default --size 256x256
render shadows-off.png builtin:default --size 256x256 --no-shadows
render lights-key-fill.png builtin:default --size 256x256 --fill -0.8,0.2,0.4
