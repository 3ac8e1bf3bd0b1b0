#!/bin/sh
# An install that moves (issue 21): `cmake --install BUILD --prefix P` (component tool), then
# the installed invoc solves an example copied to another folder, run from outside both trees
# with no model variable set, and says it reads its models from P/share/invoc/models — not from
# the source tree compiled into the build.
#   tests/app/install_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/invoc-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" --component tool >/dev/null
mkdir -p "$tmp/elsewhere"
cp "$src/examples/planar-reach.yaml" "$tmp/elsewhere/"
cd "$tmp/elsewhere"
unset INVOC_MODEL_PATH INVOC_MODEL_DIR || true
"$tmp/prefix/bin/invoc" solve planar-reach.yaml --out out --quiet
test -s out/result.json
grep -q '"status": "solved"' out/result.json
models=$("$tmp/prefix/bin/invoc" list models | head -n 1)
case "$models" in
  "models (in $tmp/prefix/share/invoc/models:"*|"models (in $tmp/prefix/share/invoc/models)") ;;
  *) echo "install_test: the installed invoc searches '$models' first" >&2; exit 1 ;;
esac
# A folder of INVOC_MODEL_PATH comes before the installation's.
mkdir -p "$tmp/more"
cp "$src/models/data/planar-2link.yaml" "$tmp/more/my-arm.yaml"
sed 's/^model: planar-2link/model: my-arm/' planar-reach.yaml > mine.yaml
INVOC_MODEL_PATH="$tmp/more" "$tmp/prefix/bin/invoc" solve mine.yaml --out out2 --quiet
echo "install_test: ok ($tmp/prefix)"
