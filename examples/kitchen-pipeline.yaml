# tracking -> cluster -> identify per cluster on the synthetic kitchen set (docs/sources.md,
# "The pipeline file"):
#
#   invoc pipeline examples/kitchen-pipeline.yaml --out results/kitchen-pipeline
#
# writes clusters.csv, cluster_<c>/ (the identify outputs of each cluster), result.json and
# summary.md (the weights per cluster beside the hidden weights of the cluster's majority type).
# Each cluster is identified from all 4 members jointly (identify_from: members), every reach
# smoothed (kitchen-identify.yaml) in a per-segment shoulder frame (shoulder_origin: median) with
# its rest frames (rest_window). Measured (docs/method.md, "Noisy recordings"): RMSD 1.2–1.6 mm
# (2 mm tracker noise; 9–12 mm before these), weights recovered across the identifiability
# report's weak direction (hand jerk against torque change) but not along it: 2 mm of noise on
# 4 reaches cannot fix that direction (cupboard (0.12, 0.25, 0.62) for (0.6, 0.3, 0.1)).
title: synthetic kitchen pipeline
source:
  tracking:
    format: tum-kitchen
    folder: ../data/synthetic-kitchen   # poses.csv + labels.csv
    segmentation: labels                # right-hand label "Reaching"
    rate: 50                            # Hz after resampling
    shoulder_origin: median             # one origin per segment (default; 'frame' adds noise)
    rest_window: 0.2                    # s of still frames around a reach: start/goal samples
cluster:
  k: 3
  method: kmedoids
  window: 20
problem: kitchen-identify.yaml
ground_truth: ../data/synthetic-kitchen/ground_truth.json
identify_from: members                  # default: all members jointly; 'medoid' for one
