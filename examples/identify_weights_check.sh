#!/bin/sh
# identify_weights_check.sh EXAMPLE INVOC FILE DIR: runs the example program and
# `invoc identify FILE --out DIR` and checks that every weight the example prints equals the
# one in DIR/result.json to 1e-9 (the same library call does both, so they agree to the last
# digit; 1e-9 leaves room for the text round trip only), and that both name the same terms.
set -eu
example=$1 invoc=$2 file=$3 dir=$4
rm -rf "$dir"
mkdir -p "$dir"
"$example" "$file" > "$dir/example.txt"
"$invoc" identify "$file" --out "$dir/cli" --quiet
awk '
  FNR == NR { if ($1 != "status") { want[$1] = $2; n++ } next }
  /^  "weights": \{/ { inside = 1; next }
  inside && /^  \}/ { inside = 0 }
  inside {
    name = $1; gsub(/[":]/, "", name); value = $2; gsub(/,/, "", value)
    if (!(name in want)) { print "result.json weight " name " not printed by the example"; bad = 1; next }
    d = want[name] - value; if (d < 0) d = -d
    if (d > 1e-9) { print name ": example " want[name] ", invoc identify " value; bad = 1 }
    seen++
  }
  END {
    if (seen != n || n == 0) { print "terms: example " n ", result.json " seen; bad = 1 }
    if (bad) exit 1
    print "weights agree (" n " terms)"
  }' "$dir/example.txt" "$dir/cli/result.json"
