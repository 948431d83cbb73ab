# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: toon-smooth
description: toon's tone bands on the surface smoothed at 5 % of the bounding radius, so they follow the form and not every small bump (RR-9225 sec. 10.1)

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  tones:
    stops: [[0.0, "#4a3658"], [1.0, "#4a3658"]]
    paint:
      - { tool: flat, range: [0.50, 0.78], value: "#c97f6a" }   # midtone
      - { tool: flat, range: [0.78, 0.93], value: "#efb48c" }   # lit
      - { tool: flat, range: [0.93, 1.00], value: "#fde2c4" }   # small hot spot

quality:
  # Normals smoothed over about 0.05 R along the surface (a Gaussian's standard deviation):
  # bumps narrower than that leave the bands alone.
  surface_scale: 0.05

layers:
  - name: base
    behavior: diffuse(key)
    color_map: tones
