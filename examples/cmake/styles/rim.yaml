stylc: 1
name: rim
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  shade: { stops: [[0, "#202430"], [1, "#8090b0"]] }
  glow: { stops: [[0, "#00000000"], [1, "#ffe0a0ff"]] }
layers:
  - { name: base, behavior: diffuse(key), color_map: shade }
  - { name: rim, behavior: "silhouette * invert(diffuse(key))", color_map: glow, blend: screen }
