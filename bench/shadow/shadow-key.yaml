# bench/shadow: the raw parametrization, so the output is shadow(key) itself (grey 0..1). The light
# from the side, as in docs/images/shadows.png, so the knot casts shadows the camera sees.
stylc: 1
name: shadow-key
lights:
  key: { azimuth: 100, elevation: 30 }
layers:
  - behavior: shadow(key)
