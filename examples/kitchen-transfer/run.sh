#!/bin/sh
# The paper's three kitchen motions (cup into an upper cupboard, placemat onto the table/oven,
# spoon into a drawer) of the synthetic kitchen set (data/synthetic-kitchen) transferred to the
# iCub right arm. Each *.yaml maps the human reach (start and goal in the human-arm frame) into
# the iCub's workspace and carries the set's hidden weights. Once `invoc identify` can read the
# set's segments, put `weights: <identify out>/result.json` under `source.icub` instead (the
# identified weights replace those in the file; docs/transfer.md).
#
#   examples/kitchen-transfer/run.sh [INVOC] [OUT]
set -e
here=$(cd "$(dirname "$0")" && pwd)
invoc=${1:-invoc}
out=${2:-results/kitchen-transfer}
for motion in cupboard table drawer; do
  "$invoc" transfer "$here/$motion.yaml" --out "$out/$motion"
done
