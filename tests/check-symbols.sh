#!/bin/sh
# libhair uses only memcpy/memset-class libc symbols: no allocator, no
# stdio, no exit, no rand, no libm (docs/architecture.md, "Conventions").
lib=${1:-build/libhair.a}
[ -f "$lib" ] || { echo "no $lib"; exit 1; }
bad=$(nm -u "$lib" | awk '$1 == "U" {print $2}' | grep -v '^hair' | sed 's/@.*//' | sort -u |
      grep -Evx 'memcpy|memset|memmove|memcmp|sqrtf|_GLOBAL_OFFSET_TABLE_')
if [ -n "$bad" ]; then
    echo "$lib calls: $bad"
    exit 1
fi
