# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: toon
description: diffuse toon shading, tone bands painted with the flat tool (RR-9225 fig. 14a, 15a)

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  tones:
    # Base coat = the shadow tone; the lit bands are painted over it, as in the paper's UI.
    stops: [[0.0, "#4a3658"], [1.0, "#4a3658"]]
    paint:
      # diffuse = 0.5 is the terminator (n.l = 0), 1 faces the light.
      - { tool: flat, range: [0.50, 0.78], value: "#c97f6a" }   # midtone
      - { tool: flat, range: [0.78, 0.93], value: "#efb48c" }   # lit
      - { tool: flat, range: [0.93, 1.00], value: "#fde2c4" }   # small hot spot

layers:
  - name: base
    behavior: diffuse(key)
    color_map: tones
