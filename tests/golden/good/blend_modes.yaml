# Every blend mode once, with stepped (nearest) and smooth (linear) maps.
stylc: 1
lights:
  key: { azimuth: 30, elevation: 30 }
  rim-light: { azimuth: 200, elevation: 10 }
maps:
  cel: { stops: [[0, 0.1], [0.5, 0.6], [0.8, 1]], interpolation: constant }
  soft: { stops: [[0, 0], [1, 1]], interpolation: smooth, resolution: 64 }
  paper: { stops: [[0, "#20202080"], [1, "#f0e8d8"]] }
layers:
  - { name: base, behavior: "map(diffuse(key), cel)", color_map: paper }
  - { name: mul, behavior: "map(silhouette, soft)", blend: multiply, opacity: 0.8 }
  - { name: scr, behavior: "specular(rim-light)", blend: screen, opacity: 0.6 }
  - { name: ovl, behavior: "curvature", blend: overlay, opacity: 0.4 }
  - { name: add, behavior: "specular(key) * specular(key)", blend: add, opacity: 0.3 }
  - { name: nrm, behavior: "thickness", blend: normal, opacity: 0.2 }
