# quality.lic_field: half. Two LICs on one guide share one half-resolution field pass (the second
# turns it 90 degrees); the tangent LIC gets a field pass of its own.
stylc: 1
quality: { lic_field: half }
lights: { key: { azimuth: 0, elevation: 30 } }
noise:
  strokes: { type: gradient, frequency: 60, lic: { field: gradient, length: 16, steps: 24 } }
  hatch: { type: gradient, frequency: 60, seed: 2, lic: { field: gradient, rotate: 90, length: 16, steps: 24 } }
  grooves: { type: gradient, frequency: 40, lic: { field: tangent, length: 12 } }
layers:
  - behavior: screen(texture(diffuse, strokes), texture(diffuse, hatch))
  - behavior: offset(silhouette, grooves, 0.3)
    blend: multiply
