#!/bin/bash
# Regenerates tests/data/golden/expected/ — the expectations of tests/app/golden_cli_test.cc —
# by running every case of tests/data/golden/cases.txt with the given `invoc` binary.
#
#   scripts/capture-golden.sh INVOC [CASE…]
#
# The expectations in the repository were captured from the binary built from f7d661f, the
# commit before the re-cut of issue 14 (formulation/, pipeline/, report/): their independent
# reason is "the behaviour before the re-cut". Regenerate them only for a deliberate change of
# behaviour, and say so in the commit.
#
# Per case, expected/NAME/ holds `status` (the exit status) and each compared stream or output
# file: stdout/stderr and CSV files as text, JSON files parsed and rewritten without what changes
# from run to run (timings, the `files` manifest of sizes and hashes); in all of them the case's
# output folder reads OUT and the repository root SRC. The test applies the same normalisation
# to its own run before comparing (the dropped keys are in tests/data/golden/volatile-keys.txt).
# The binary reads its models from its build's models/data, or from INVOC_MODEL_DIR. The
# binary of f7d661f refuses today's models/data/icub-arm.yaml (its `transfer:` block came
# later); to capture from it again, give it f7d661f's model files:
#   git archive f7d661f models/data | tar -x -C /tmp/m && INVOC_MODEL_DIR=/tmp/m/models/data \
#     scripts/capture-golden.sh /path/to/old/invoc
# (the one message that names the model folder, bad-negative-mass's, then names /tmp/m).
set -euo pipefail
invoc=$(realpath "${1:?usage: scripts/capture-golden.sh INVOC [CASE...]}")
shift
src=$(cd "$(dirname "$0")/.." && pwd)
golden=$src/tests/data/golden
# GOLDEN_EXPECTED: another folder to capture into (to measure the run-to-run spread).
target=${GOLDEN_EXPECTED:-$golden/expected}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The JSON keys dropped on both sides (timings, the manifest): one list for both.
volatile_keys=$(grep -v '^#' "$golden/volatile-keys.txt")

normalize_text() {  # FILE OUT: the paths replaced in place
  sed -i -e "s#$2#OUT#g" -e "s#$src#SRC#g" "$1"
}

normalize_json() {  # IN OUT-FILE OUTDIR
  python3 - "$1" "$2" "$3" "$src" "$volatile_keys" <<'PY'
import json, sys
path, target, out, src, keys = sys.argv[1:6]
keys = set(keys.split())
def walk(v):
    if isinstance(v, dict):
        return {k: walk(x) for k, x in v.items() if k not in keys}
    if isinstance(v, list):
        return [walk(x) for x in v]
    if isinstance(v, str):
        return v.replace(out, "OUT").replace(src, "SRC")
    return v
with open(path) as f:
    doc = json.load(f)
with open(target, "w") as f:
    json.dump(walk(doc), f, indent=1, sort_keys=True)
    f.write("\n")
PY
}

captured=0
while read -r name compare args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  if (($# > 0)); then
    wanted=0
    for c in "$@"; do [[ "$c" == "$name" ]] && wanted=1; done
    ((wanted)) || continue
  fi
  dir=$work/$name
  out=$dir/out
  mkdir -p "$dir/cwd"
  words=()
  for w in $args; do
    w=${w//IN/$src/tests/data/golden/inputs}
    w=${w//SRC/$src}
    w=${w//OUT/$out}
    words+=("$w")
  done
  status=0
  (cd "$dir/cwd" && "$invoc" "${words[@]}" >"$dir/stdout" 2>"$dir/stderr" </dev/null) || status=$?
  expected=$target/$name
  rm -rf "$expected"
  mkdir -p "$expected"
  echo "$status" >"$expected/status"
  if [[ "$compare" != "-" ]]; then
    IFS=, read -ra items <<<"$compare"
    for item in "${items[@]}"; do
      case "$item" in
        stdout|stderr) from=$dir/$item ;;
        *) from=$out/$item ;;
      esac
      dest=$expected/${item//\//__}
      if [[ ! -f "$from" ]]; then
        echo "capture-golden.sh: $name: no $item" >&2
        exit 1
      fi
      case "$item" in
        *.json) normalize_json "$from" "$dest" "$out" ;;
        *) cp "$from" "$dest"; normalize_text "$dest" "$out" ;;
      esac
    done
  fi
  echo "$name: exit $status"
  captured=$((captured + 1))
done <"$golden/cases.txt"
echo "capture-golden.sh: $captured cases from $invoc into $target"
