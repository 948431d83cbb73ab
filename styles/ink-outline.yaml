# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: ink-outline
description: the paper's toon with ink outlines of constant width on every contour, inner ones included (RR-9225 sec. 10.1)

lights:
  key: { azimuth: 35, elevation: 40 }

params:
  # contour = 1 at 12 pixels (at 1080 lines) from the nearest contour.
  contour_width: 12

maps:
  tones:
    stops: [[0.0, "#4a3658"], [1.0, "#4a3658"]]
    paint:
      - { tool: flat, range: [0.50, 0.78], value: "#c97f6a" }
      - { tool: flat, range: [0.78, 0.93], value: "#efb48c" }
      - { tool: flat, range: [0.93, 1.00], value: "#fde2c4" }
  # Opaque ink within 5 pixels (at 1080 lines) of a contour, a 2-pixel ramp after it.
  ink:
    stops: [[0.0, "#1b1420ff"], [0.42, "#1b1420ff"], [0.58, "#1b142000"], [1.0, "#1b142000"]]

layers:
  - name: base
    behavior: diffuse(key)
    color_map: tones
  - name: outline
    behavior: contour
    color_map: ink
