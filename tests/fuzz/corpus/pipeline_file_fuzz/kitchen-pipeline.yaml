# tracking -> cluster -> identify per cluster on the synthetic kitchen set (docs/sources.md,
# "The pipeline file"):
#
#   invoc pipeline examples/kitchen-pipeline.yaml --out results/kitchen-pipeline
#
# writes clusters.csv, cluster_<c>/ (the identify outputs of each representative), result.json
# and summary.md (the weights per cluster beside the hidden weights of the cluster's majority
# type). k-medoids: each representative is a recorded reach (with its 2 mm tracker noise).
title: synthetic kitchen pipeline
source:
  tracking:
    format: tum-kitchen
    folder: ../data/synthetic-kitchen   # poses.csv + labels.csv
    segmentation: labels                # right-hand label "Reaching"
    rate: 50                            # Hz after resampling
cluster:
  k: 3
  method: kmedoids
  window: 20
problem: kitchen-identify.yaml
ground_truth: ../data/synthetic-kitchen/ground_truth.json
