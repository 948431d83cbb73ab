# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: toon-cells
description: toon shading offset by cellular noise at two scales (RR-9225 fig. 14c and 14d)

lights:
  key: { azimuth: 110, elevation: 30 }

noise:
  cells: { type: cellular, frequency: 12.1, regularity: 0.3, seed: 11 }

maps:
  tones:
    stops: [[0.0, "#3b2030"], [0.5, "#3b2030"], [0.5, "#d9776a"], [1.0, "#ffc3a8"]]
  ink:
    stops: [[0.0, "#1a0d14ff"], [0.5, "#1a0d14ff"], [0.5, "#1a0d1400"], [1.0, "#1a0d1400"]]

layers:
  - name: fine
    # fig. 14c: a small offset scale only nibbles at the terminator.
    behavior: offset(diffuse, cells, 0.15)
    color_map: tones
  - name: coarse
    # fig. 14d: a large scale carves whole cells out of the lit side, as ink.
    behavior: offset(diffuse, cells, 0.6)
    color_map: ink
    opacity: 0.6
