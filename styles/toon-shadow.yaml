# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: toon-shadow
description: the paper's diffuse toon (RR-9225 fig. 14a) with cast shadows, which take the shadow tone

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  tones:
    # Base coat = the shadow tone; the lit bands are painted over it, as in styles/toon.yaml.
    stops: [[0.0, "#4a3658"], [1.0, "#4a3658"]]
    paint:
      - { tool: flat, range: [0.50, 0.78], value: "#c97f6a" }   # midtone
      - { tool: flat, range: [0.78, 0.93], value: "#efb48c" }   # lit
      - { tool: flat, range: [0.93, 1.00], value: "#fde2c4" }   # small hot spot

layers:
  - name: base
    # In a cast shadow (shadow 0) diffuse is halved, below the terminator's 0.5: the shadow tone.
    behavior: multiply(diffuse(key), screen(shadow(key), 0.5))
    color_map: tones
