#!/bin/sh
# make install into a staging directory, then build and run a program
# against it through pkg-config, linking the static and then the shared
# library. Then install again with other prefixes, one after the other in
# the same build directory: each hair.pc must name its own prefix (it is
# regenerated when PREFIX changes, not left from the earlier install).
BUILD=${1:-build}
CC=${2:-cc}
stage=$(mktemp -d) || exit 1
trap 'rm -rf "$stage"' EXIT

# install PREFIX DIR: make install PREFIX=PREFIX DESTDIR=DIR
install_to() {
    # a make of its own, not a job of the make that runs the tests
    env -u MAKEFLAGS -u MFLAGS make -s install BUILD="$BUILD" PREFIX="$1" DESTDIR="$2" >/dev/null || { echo "make install PREFIX=$1 failed"; exit 1; }
}

# prefix_of DIR PREFIX: the prefix the installed hair.pc states
prefix_of() {
    sed -n 's/^prefix=//p' "$1$2/lib/pkgconfig/hair.pc"
}

install_to /usr "$stage/a"
for f in usr/include/hair/hair.h usr/lib/libhair.a usr/lib/libhair.so usr/lib/libhair.so.0 usr/lib/pkgconfig/hair.pc; do
    [ -e "$stage/a/$f" ] || { echo "install did not create $f"; exit 1; }
done
export PKG_CONFIG_SYSROOT_DIR="$stage/a" PKG_CONFIG_LIBDIR="$stage/a/usr/lib/pkgconfig"
cflags=$(pkg-config --cflags hair) && libs=$(pkg-config --libs hair) || exit 1
$CC -std=c99 $cflags -o "$stage/basic-static" examples/basic.c "$stage/a/usr/lib/libhair.a" || exit 1
"$stage/basic-static" >/dev/null || exit 1
$CC -std=c99 $cflags -o "$stage/basic-shared" examples/basic.c $libs || exit 1
LD_LIBRARY_PATH="$stage/a/usr/lib" "$stage/basic-shared" >/dev/null || exit 1
LD_LIBRARY_PATH="$stage/a/usr/lib" ldd "$stage/basic-shared" | grep -q "$stage/a/usr/lib/libhair.so.0" || { echo "not linked to the installed libhair.so.0"; exit 1; }

# another prefix after the first, then the first again
install_to /opt/libhair "$stage/b"
[ "$(prefix_of "$stage/b" /opt/libhair)" = /opt/libhair ] ||
    { echo "make install PREFIX=/opt/libhair after PREFIX=/usr installed a hair.pc with prefix=$(prefix_of "$stage/b" /opt/libhair)"; exit 1; }
export PKG_CONFIG_SYSROOT_DIR="$stage/b" PKG_CONFIG_LIBDIR="$stage/b/opt/libhair/lib/pkgconfig"
set -- $(pkg-config --cflags hair)
[ "$*" = "-I$stage/b/opt/libhair/include" ] || { echo "pkg-config --cflags: $*"; exit 1; }
install_to /usr "$stage/c"
[ "$(prefix_of "$stage/c" /usr)" = /usr ] || { echo "make install PREFIX=/usr after PREFIX=/opt/libhair: prefix=$(prefix_of "$stage/c" /usr)"; exit 1; }
exit 0
