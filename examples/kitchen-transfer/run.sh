#!/bin/sh
# The paper's three kitchen motions — cup into an upper cupboard, placemat onto the table (oven),
# spoon into a drawer — identified from the synthetic kitchen set (data/synthetic-kitchen) and
# transferred to the iCub right arm, in one command:
#
#   examples/kitchen-transfer/run.sh [INVOC] [OUT]
#
# 1. `invoc pipeline examples/kitchen-pipeline.yaml`: TUM-layout tracking data → DTW k-medoids
#    clusters → KKT identification of each cluster from all its members jointly (OUT/pipeline/).
# 2. For each motion, the cluster whose majority type it is (from OUT/pipeline/summary.md) gives
#    the identified weights: a copy of <motion>.yaml gets `weights: OUT/pipeline/cluster_<c>/
#    result.json` under source.icub (OUT/inputs/<motion>.yaml), which replaces the weights in the
#    file (docs/transfer.md), and `human.file: OUT/pipeline/representative_<c>.csv` (the
#    cluster's medoid recording, the human path the robot's is compared with), and `invoc
#    transfer` solves it on the iCub (OUT/<motion>/).
# Everything is written under OUT.
#
# The <motion>.yaml files alone (`invoc transfer examples/kitchen-transfer/cupboard.yaml`) run
# with the set's hidden weights instead.
set -e
here=$(cd "$(dirname "$0")" && pwd)
invoc=${1:-invoc}
out=${2:-results/kitchen-transfer}
mkdir -p "$out"
out=$(cd "$out" && pwd)
"$invoc" pipeline "$here/../kitchen-pipeline.yaml" --out "$out/pipeline" --quiet
for motion in cupboard table drawer; do
  # Summary rows: | cluster | size | representative | weights | RMSD | status | time | majority type | …
  cluster=$(awk -F'|' -v m="$motion" '$9 ~ "^ *"m" " {gsub(/ /, "", $2); print $2; exit}' \
    "$out/pipeline/summary.md")
  if [ -z "$cluster" ]; then
    echo "run.sh: no cluster has '$motion' as its majority type; see $out/pipeline/summary.md" >&2
    exit 1
  fi
  weights="$out/pipeline/cluster_$cluster/result.json"
  # The copy goes under OUT (nothing is written into the source tree), named as the motion so
  # that the figures' titles name it; the motion files name no other file by a relative path
  # (model by name, weights by the absolute path above), so the copy means what the original
  # does.
  mkdir -p "$out/inputs"
  file="$out/inputs/$motion.yaml"
  # The cluster's human motion (OUT/pipeline/representative_<c>.csv, its medoid's recording)
  # becomes the human path between the file's start and goal: result.json's
  # hand_path.human_line_deviation_relative compares the robot's path with it (docs/transfer.md).
  human="$out/pipeline/representative_$cluster.csv"
  sed -e "s|^  icub:\$|  icub:\n    weights: $weights|" \
      -e "s|^    human:\$|    human:\n      file: $human|" "$here/$motion.yaml" > "$file"
  echo "$motion: cluster $cluster, weights from $weights"
  "$invoc" transfer "$file" --out "$out/$motion"
done
echo "wrote $out/{pipeline,inputs,cupboard,table,drawer}"
