#!/bin/sh
# make install into a staging directory, then build and run a program
# against it through pkg-config, linking the static and then the shared
# library.
BUILD=${1:-build}
CC=${2:-cc}
stage=$(mktemp -d) || exit 1
trap 'rm -rf "$stage"' EXIT
make -s install BUILD="$BUILD" PREFIX=/usr DESTDIR="$stage" >/dev/null || exit 1
for f in usr/include/hair/hair.h usr/lib/libhair.a usr/lib/libhair.so usr/lib/libhair.so.0 usr/lib/pkgconfig/hair.pc; do
    [ -e "$stage/$f" ] || { echo "install did not create $f"; exit 1; }
done
export PKG_CONFIG_SYSROOT_DIR="$stage" PKG_CONFIG_LIBDIR="$stage/usr/lib/pkgconfig"
cflags=$(pkg-config --cflags hair) && libs=$(pkg-config --libs hair) || exit 1
$CC -std=c99 $cflags -o "$stage/basic-static" examples/basic.c "$stage/usr/lib/libhair.a" || exit 1
"$stage/basic-static" >/dev/null || exit 1
$CC -std=c99 $cflags -o "$stage/basic-shared" examples/basic.c $libs || exit 1
LD_LIBRARY_PATH="$stage/usr/lib" "$stage/basic-shared" >/dev/null || exit 1
LD_LIBRARY_PATH="$stage/usr/lib" ldd "$stage/basic-shared" | grep -q "$stage/usr/lib/libhair.so.0" || { echo "not linked to the installed libhair.so.0"; exit 1; }
