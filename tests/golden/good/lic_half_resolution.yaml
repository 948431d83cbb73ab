# quality.lic_resolution: half. Each LIC pass filters at the even pixels only and writes the
# surface key beside its result; the style pass upsamples both against its own depth.
stylc: 1
quality: { lic_resolution: half }
lights: { key: { azimuth: 0, elevation: 30 } }
noise:
  strokes: { type: gradient, frequency: 60, lic: { field: gradient, length: 16, steps: 24 } }
  grooves: { type: gradient, frequency: 40, lic: { field: tangent, length: 12 } }
layers:
  - behavior: texture(diffuse, strokes)
  - behavior: offset(silhouette, grooves, 0.3)
    blend: multiply
