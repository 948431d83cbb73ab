stylc: 1
lihgts:
  key: { azimuth: 10, elevation: 20, intesity: 2 }
maps:
  m: { stops: [[0, 0]], interp: smooth }
quality: { acos_degre: 3 }
layers:
  - behavior: silhouette
    colour_map: m
    opcity: 0.5
    wibble: 1
