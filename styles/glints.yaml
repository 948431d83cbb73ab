# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: glints
description: a specular highlight offset by high-frequency cellular noise, glinting (RR-9225 fig. 15f)

lights:
  key: { azimuth: 20, elevation: 35 }

noise:
  sparkle: { type: cellular, frequency: 69, regularity: 0.0, seed: 5 }

maps:
  body:
    stops: [[0.0, "#0d1b2a"], [0.6, "#1b3a5c"], [1.0, "#4d7ea8"]]
    interpolation: smooth
  hard-spot:
    # Only the very top of the offset specular survives: isolated sparkles.
    stops: [[0.0, 0.0], [0.94, 0.0], [0.95, 1.0], [1.0, 1.0]]
  white:
    stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]]

layers:
  - name: body
    behavior: diffuse
    color_map: body
  - name: glints
    # The noise is solid: sparkles stay on the surface when the light moves.
    behavior: specular
    perturb:
      - { offset: { noise: sparkle, scale: 0.16 } }
    value_map: hard-spot
    color_map: white
    blend: add
