#!/bin/sh
# check-bench.sh BUILD [PYTHON]: hair-bench works as a tool: --list names
# the cases, a small update case prints one JSON object per line with the
# ratios to its same-run references for the default and the curly style
# (and the reference made the library's strands), a readable line without
# --json, and bad arguments exit 2 with
# a message. Timings are not checked: benches measure, tests do not.
set -u
BUILD=${1:-build}
PYTHON=${2:-python3}
B=$BUILD/hair-bench
fail() { echo "check-bench: $*"; exit 1; }
list=$("$B" --list) || fail "--list failed"
for c in update update_one_leaf assign_owners edit_step render build_example; do
    printf '%s\n' "$list" | grep -q "^$c " || fail "--list does not name $c"
done
json=$("$B" update --strands 2000 --segments 20 --threads 2 --runs 2 --json) || fail "update --json failed"
[ "$(printf '%s\n' "$json" | wc -l)" -eq 4 ] || fail "update of the default and curly styles on 1 and 2 threads: expected 4 lines, got: $json"
printf '%s\n' "$json" | "$PYTHON" -c '
import json, sys
styles = []
for line in sys.stdin:
    r = json.loads(line)
    assert r["bench"] == "update" and r["strands"] == 2000 and r["segments"] == 20, r
    for k in ("ratio_to_reference", "ratio_to_reference_warm", "fraction_of_store_bound_out_of_cache", "fraction_of_store_bound_in_cache"):
        assert r[k] > 0, (k, r)
    assert r["reference_max_cm"] < (0.15 if r["style"] == "curly" else 0.05), r
    styles.append(r["style"])
assert sorted(styles) == ["curly", "curly", "default", "default"], styles
' || fail "the JSON lines are not what they should be: $json"
text=$("$B" update_one_leaf --strands 1000 --runs 1) || fail "update_one_leaf failed"
printf '%s\n' "$text" | grep -q '^update_one_leaf .*median_us=' || fail "no readable update_one_leaf line: $text"
"$B" --runs 0 >/dev/null 2>"$BUILD/check-bench.err" && fail "--runs 0 was accepted"
grep -q "runs" "$BUILD/check-bench.err" || fail "--runs 0: no message naming it"
"$B" nosuchcase >/dev/null 2>"$BUILD/check-bench.err"; [ $? -eq 2 ] || fail "an unknown case did not exit 2"
"$B" --style nosuch >/dev/null 2>"$BUILD/check-bench.err"; grep -q "curly" "$BUILD/check-bench.err" || fail "--style nosuch: the styles are not listed"
echo "check-bench: --list, update --json, a readable line and bad arguments as expected"
