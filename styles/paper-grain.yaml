# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: paper-grain
description: toon tones over a paper grain that keeps its size on screen under zoom and sticks to the surface (space screen; RR-9225 sec. 10.1, after Bénard et al. 2009)

lights:
  key: { azimuth: 100, elevation: 25 }

noise:
  # About 90 cycles per view height at every distance: the grain's octaves follow the zoom
  # (space: screen, docs/noise.md), where object space would grow with the object on screen.
  paper: { type: gradient, frequency: 90, octaves: 2, gain: 0.7, space: screen, seed: 11 }

maps:
  tones:
    stops: [[0.0, "#2c3148"], [0.45, "#2c3148"], [0.5, "#9aa3b8"], [0.62, "#9aa3b8"], [0.67, "#efe6d2"], [1.0, "#fbf6ea"]]

layers:
  - name: toon
    # The grain moves the tone boundaries: they fray like pencil on paper, at the same grain size
    # whether the camera is near or far.
    behavior: diffuse(key)
    perturb:
      - { offset: { noise: paper, scale: 0.25 } }
    color_map: tones
