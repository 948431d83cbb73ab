stylc: 2
layers:
  - behavior: silhouette
