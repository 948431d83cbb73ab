stylc: 1
maps:
  wide: { stops: [[0, 0], [1, 1]], resolution: 1000000000000 }
layers:
  - behavior: map(silhouette, wide)
