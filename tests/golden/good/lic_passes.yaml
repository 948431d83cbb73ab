# Two LIC noises: one used (gradient field of diffuse), one unused (no pass for it).
stylc: 1
lights: { key: { azimuth: 0, elevation: 30 } }
noise:
  strokes:
    type: gradient
    frequency: 60
    lic: { field: gradient, rotate: 90, length: 16, steps: 24 }
  unused: { type: gradient, lic: { field: tangent } }
layers:
  - behavior: texture(diffuse, strokes)
