stylc: 1
lights: { key: { azimuth: 0, elevation: 30 } }
noise:
  a: { type: gradient, frequency: 20, lic: { field: gradient } }
  b: { type: gradient, frequency: 30, lic: { field: gradient, rotate: 90 } }
layers:
  # b follows the gradient of an expression that holds the smeared a: a LIC of a LIC.
  - behavior: texture(texture(diffuse, a), b)
