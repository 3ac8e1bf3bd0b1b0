source:
  tracking: { files: [a.csv, b.csv] }
cluster:
  methd: kmeans
