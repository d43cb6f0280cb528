#!/bin/sh
# Checks the arrows between libhair's source files against the layer table
# of docs/architecture.md: every #include "..." of libhair/src and every
# call or data reference between the built objects (nm: which object
# defines a symbol, which one uses it) must point to a lower layer, or,
# inside a layer marked "ordered", to a file listed before it (a layer
# marked "independent" allows no arrow inside it). A file may always use
# its own header (same name, .h). Fails naming the file, the symbol and the
# layers of every other arrow, every source file missing from the table
# and every table entry that is not a source file.
#
# usage: check-layers.sh [BUILD [DOC [SRC]]]   (build, docs/architecture.md, libhair/src)
BUILD=${1:-build}
DOC=${2:-docs/architecture.md}
SRC=${3:-libhair/src}
NM=${NM:-nm}
tmp=${TMPDIR:-/tmp}/check-layers.$$
trap 'rm -f "$tmp".*' EXIT HUP INT PIPE TERM

[ -f "$DOC" ] || { echo "check-layers: $DOC not found"; exit 1; }

# The table: the rows between the two markers, "| N | name | mode | files | ... |".
awk '/<!-- layer table begin -->/ { on = 1; next }
     /<!-- layer table end -->/ { on = 0 }
     on && /^\|/ {
         n = split($0, col, "|")
         layer = col[2]; gsub(/[ `]/, "", layer)
         if (layer !~ /^[0-9]+$/) next
         name = col[3]; gsub(/^[ `]+|[ `]+$/, "", name); gsub(/ /, "_", name)
         mode = col[4]; gsub(/[ `]/, "", mode)
         files = col[5]; gsub(/`/, " ", files)
         m = split(files, f, " ")
         for (i = 1; i <= m; i++) if (f[i] != "") print f[i], layer, name, mode, ++pos
     }' "$DOC" > "$tmp.table"
[ -s "$tmp.table" ] || { echo "check-layers: no layer table between <!-- layer table begin/end --> in $DOC"; exit 1; }

status=0
for f in "$SRC"/*.c "$SRC"/*.h "$SRC"/*.inc; do
    [ -e "$f" ] || continue
    b=${f##*/}
    grep -q "^$b " "$tmp.table" || { echo "check-layers: $SRC/$b is in no layer of $DOC"; status=1; }
done
awk '$4 != "ordered" && $4 != "independent" && !seen[$2]++ {
         name = $3; gsub(/_/, " ", name)
         print "check-layers: layer " $2 " (" name ") is \"" $4 "\", not \"ordered\" or \"independent\""; bad = 1
     }
     END { exit bad }' "$tmp.table" || status=1
while read -r b layer name mode pos; do
    [ -e "$SRC/$b" ] || { echo "check-layers: $DOC lists $b (layer $layer), which is not in $SRC"; status=1; }
done < "$tmp.table"

# Include arrows: "from to symbol".
: > "$tmp.arrows"
for f in "$SRC"/*.c "$SRC"/*.h; do
    [ -e "$f" ] || continue
    b=${f##*/}
    sed -n 's/^[ \t]*#[ \t]*include[ \t]*"\([^"]*\)".*/\1/p' "$f" | while read -r inc; do
        case $inc in hair/*) continue ;; esac
        echo "$b ${inc##*/} #include-\"$inc\""
    done >> "$tmp.arrows"
done

# Call arrows from the objects of this build.
: > "$tmp.defs"
: > "$tmp.uses"
for c in "$SRC"/*.c; do
    [ -e "$c" ] || continue
    b=${c##*/}
    o=$BUILD/obj/${b%.c}.o
    if [ ! -f "$o" ] || [ "$c" -nt "$o" ]; then
        echo "check-layers: $o is missing or older than $c (build the library first: make lib)"
        status=1
        continue
    fi
    $NM -g --defined-only "$o" | awk -v f="$b" 'NF >= 3 { print $3, f }' >> "$tmp.defs"
    $NM -u "$o" | awk -v f="$b" '{ print $NF, f }' >> "$tmp.uses"
done
sort -u "$tmp.defs" > "$tmp.defs.s"
sort -u "$tmp.uses" > "$tmp.uses.s"
join "$tmp.uses.s" "$tmp.defs.s" | awk '{ print $2, $3, $1 }' >> "$tmp.arrows"

# Judge every arrow against the table.
awk -v doc="$DOC" '
    FNR == NR { layer[$1] = $2; lname[$1] = $3; gsub(/_/, " ", lname[$1]); mode[$1] = $4; pos[$1] = $5; next }
    {
        from = $1; to = $2; sym = $3
        if (from == to) next
        stem_from = from; sub(/\.[a-z]+$/, "", stem_from)
        stem_to = to; sub(/\.[a-z]+$/, "", stem_to)
        if (!(from in layer) || !(to in layer)) next # reported above
        pair = from " " to
        if (!(pair in seen)) { seen[pair] = 1; arrows++ }
        sub(/^#include-/, "#include ", sym)
        where = from " (layer " layer[from] " " lname[from] ") -> " to " (layer " layer[to] " " lname[to] ")"
        why = ""
        if (layer[to] + 0 > layer[from] + 0) why = "upward arrow"
        else if (layer[to] == layer[from] && stem_from != stem_to) {
            if (mode[from] == "independent") why = "sideways arrow inside independent layer " layer[from] " " lname[from]
            else if (pos[to] + 0 > pos[from] + 0) why = "sideways arrow to a file listed after it in layer " layer[from] " " lname[from]
        }
        if (why == "") next
        print "check-layers: " why ": " where ": " sym
        if (!(pair in wrong)) { wrong[pair] = 1; bad++ }
    }
    END {
        printf "check-layers: %d arrows between files, %d of them against the layers of %s\n", arrows, bad + 0, doc
        exit bad > 0
    }' "$tmp.table" "$tmp.arrows" || status=1
exit $status
