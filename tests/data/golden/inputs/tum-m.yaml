source:
  tracking: { format: tum-kitchen, folder: tum-m, segmentation: speed }
cluster: { k: 2 }
