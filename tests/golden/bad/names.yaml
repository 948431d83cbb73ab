stylc: 1
lights:
  "bad name": { azimuth: 0, elevation: 0 }
maps:
  9lives: { stops: [[0, 0]] }
layers:
  - behavior: silhouette
