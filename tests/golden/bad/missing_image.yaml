stylc: 1
maps:
  ramp: { image: ramps/does-not-exist.png, row: 0 }
  both: { image: x.png, stops: [[0, 0]] }
  neither: { interpolation: smooth }
layers:
  - behavior: silhouette
    color_map: ramp
