#!/bin/sh
# The hair tool's info and validate on hair made by others: TressFX files
# of ../shared/data (binary 4.0 with zero-length strands, ASCII 2.0).
# Exits 77 (skipped) when the data is absent, so that a missing directory
# is reported as a skip, never as a pass.
set -e
hair=${1:-build/hair}
data=${2:-../shared/data}
if [ ! -d "$data/tressfx_ratboy" ] || [ ! -d "$data/tressfx2_ascii_ruby" ]; then
    echo "no shared data at $data (HAIR_DATA_DIR)"
    exit 77
fi
"$hair" info "$data/tressfx_ratboy/Ratboy_mohawk.tfx" --scale 100 | grep -q "^zero-length strands: 4"
"$hair" validate "$data/tressfx2_ascii_ruby/ruby_short_hair_16_guide.tfx" | grep -q "1867 strands"
"$hair" info "$data/tressfx2_ascii_ruby/ruby_short_hair_16_guide.tfx" | grep -q "^format: TressFX 2.0"
