# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: cross-hatching
description: light-dependent cross-hatching, strokes along the shading's isolines, a second set in the darks (RR-9225 sec. 6.1)

lights:
  key: { azimuth: 95, elevation: 35 }

noise:
  # High-frequency, high-contrast noise smeared along the isolines of the diffuse shading
  # (rotate 90): strokes that wrap around the form and move with the light.
  strokes: { type: gradient, frequency: 121, amplitude: 2.5, seed: 4, lic: { field: gradient, rotate: 90, length: 40, steps: 24 } }
  cross: { type: gradient, frequency: 121, amplitude: 2.5, seed: 8, lic: { field: gradient, length: 40, steps: 24 } }

maps:
  # Ink where the smeared noise falls below the (offset) tone: darker parts get more ink.
  ink-light: { stops: [[0.0, 1.0], [0.56, 1.0], [0.64, 0.0], [1.0, 0.0]], interpolation: smooth }
  ink-dark: { stops: [[0.0, 1.0], [0.42, 1.0], [0.48, 0.0], [1.0, 0.0]], interpolation: smooth }
  ink: { stops: [[0.0, "#1e1a2e00"], [1.0, "#1e1a2eff"]] }
  paper: { stops: [[0.0, "#efe8d8"], [1.0, "#fbf7ee"]] }

layers:
  - name: paper
    behavior: diffuse
    color_map: paper
  - name: hatch
    behavior: map(offset(diffuse, strokes, 0.5), ink-light)
    color_map: ink
  - name: crosshatch
    behavior: map(offset(diffuse, cross, 0.5), ink-dark)
    color_map: ink
