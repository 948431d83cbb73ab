stylc: 1
name: [not, a, string]
lights:
  key: { azimuth: "35", elevation: [40] }
params: { curvature_scale: true }
maps:
  m: { stops: "not a list", resolution: 25.5 }
  n: { stops: [[0, 0, 1]] }
layers:
  - behavior: { not: a string }
  - behavior: silhouette
    opacity: high
    enabled: 1
  - behavior: silhouette
    blend: 3
