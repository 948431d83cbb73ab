# One diffuse(key), three layers: CSE makes it one computation.
stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  bands: { stops: [[0, 0], [0.45, 0], [0.55, 1], [1, 1]] }
  shade: { stops: [[0, "#1b2440"], [1, "#e8d0b0"]] }
  lit: { stops: [[0, "#ffffff00"], [1, "#ffffffff"]] }
layers:
  - name: base
    behavior: diffuse(key)
    color_map: shade
  - name: bands
    behavior: map(diffuse, bands)
    color_map: lit
    blend: multiply
    opacity: 0.5
  - name: rim
    behavior: invert(silhouette) * diffuse()
    blend: screen
    opacity: 0.25
