stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  toon: { stops: [[0, 0], [1, 1]] }
  warm: { stops: [[0, "#000000"], [1, "#ff8000"]] }
noise:
  grain: { type: gradient }
layers:
  - behavior: difuse(key)
  - behavior: diffuse(kee) * map(silhouette, tooon)
  - behavior: silhoutte
    color_map: wram
  - behavior: offset(curvature, grian, 0.5)
  - behavior: toon
  - behavior: warp(silhouette)
