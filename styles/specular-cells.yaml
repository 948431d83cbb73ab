# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: specular-cells
description: a hard specular highlight offset by cellular noise into complex shapes (RR-9225 fig. 12 bottom)

lights:
  key: { azimuth: 25, elevation: 30 }

noise:
  cells: { type: cellular, frequency: 15.6, regularity: 0.6, seed: 2 }

maps:
  plastic:
    stops: [[0.0, "#401010"], [1.0, "#d04040"]]
  spot:
    stops: [[0.0, 0.0], [0.9, 0.0], [0.9, 1.0], [1.0, 1.0]]
  white:
    stops: [[0.0, "#ffffff00"], [1.0, "#fff4e8ff"]]

layers:
  - name: base
    behavior: diffuse
    color_map: plastic
  - name: highlight
    behavior: map(offset(specular, cells, 0.12), spot)
    color_map: white
