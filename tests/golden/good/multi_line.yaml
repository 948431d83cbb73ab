# Block scalars and quoted expressions are fine too.
stylc: 1
name: "quoted: name"
description: >
  A folded description
  over two lines.
lights: { key: { azimuth: -45, elevation: 60, intensity: 0.8 } }
layers:
  - behavior: "multiply(diffuse, screen(silhouette, 0.2))"
  - behavior: >-
      invert(specular)
    blend: multiply
