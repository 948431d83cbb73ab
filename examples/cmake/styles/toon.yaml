stylc: 1
name: toon
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  bands: { interpolation: constant, stops: [[0, "#3a2c4a"], [0.55, "#c97f6a"], [0.85, "#f0d6b8"]] }
layers:
  - { name: base, behavior: diffuse(key), color_map: bands }
