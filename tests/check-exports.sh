#!/bin/sh
# The shared library exports the public API (hair_*) and nothing else.
lib=${1:-build/libhair.so}
[ -f "$lib" ] || { echo "no $lib"; exit 1; }
bad=$(nm -D --defined-only "$lib" | awk '$2 ~ /[TDBR]/ {print $3}' | grep -v '^hair_' | grep -v '^_')
internal=$(nm -D --defined-only "$lib" | awk '{print $3}' | grep '^hair__')
if [ -n "$bad$internal" ]; then
    echo "unexpected exports: $bad $internal"
    exit 1
fi
n=$(nm -D --defined-only "$lib" | awk '{print $3}' | grep -c '^hair_')
[ "$n" -ge 40 ] || { echo "only $n hair_ symbols exported"; exit 1; }
