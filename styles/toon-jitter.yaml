# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: toon-jitter
description: toon terminator offset by gradient noise (RR-9225 fig. 12 top, fig. 14b)

lights:
  key: { azimuth: 100, elevation: 25 }

noise:
  # A few octaves of Perlin noise, 8.7 cycles per radius of the object's bounding sphere
  # (noise is in object space: positions over the sphere's radius, docs/style-format.md).
  grain: { type: gradient, frequency: 8.7, octaves: 3, seed: 7 }

maps:
  tones:
    stops: [[0.0, "#28324a"], [0.5, "#28324a"], [0.5, "#e8c9a0"], [1.0, "#f6e2c4"]]

layers:
  - name: toon
    # offset moves the parametrization before the hard step: the terminator wobbles, the
    # tones stay flat (a bumpy look without touching the geometry).
    behavior: diffuse(key)
    perturb:
      - { offset: { noise: grain, scale: 0.35 } }
    color_map: tones
