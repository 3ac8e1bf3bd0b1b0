# invoc cluster data/synthetic-kitchen/cluster.yaml: DTW + k-means (DBA) of the reaches of the
# synthetic set, k chosen by silhouette (docs/sources.md).
title: synthetic kitchen reaches
source:
  tracking:
    format: tum-kitchen
    folder: ../data/synthetic-kitchen                 # poses.csv + labels.csv next to this file
    segmentation: labels      # right-hand label "Reaching"
    rate: 50                  # Hz after resampling
cluster:
  k: auto
  k_range: [2, 6]
  method: kmeans
  window: 20
