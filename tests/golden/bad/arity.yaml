stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  m: { stops: [[0, 0], [1, 1]] }
noise:
  n: { type: gradient }
layers:
  - behavior: invert()
  - behavior: map(silhouette)
  - behavior: silhouette(key)
  - behavior: diffuse(key, key)
  - behavior: offset(silhouette, n)
  - behavior: texture(silhouette, n, 1)
  - behavior: multiply()
  - behavior: map(silhouette, 0.5)
  - behavior: offset(silhouette, n, key)
  - behavior: diffuse(0.5)
