# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: brushed-metal
description: the metallic style with an offset by noise smeared along the tangents, brushed metal (RR-9225 fig. 15h)

lights:
  key: { azimuth: 35, elevation: 40 }

noise:
  # Fine noise smeared along the surface tangents: long streaks that follow the object's
  # parametrization, like the grooves left by brushing.
  grooves: { type: gradient, frequency: 138, octaves: 2, seed: 9, lic: { field: tangent, length: 24, steps: 16 } }

maps:
  steel:
    stops:
      - [0.00, "#16191d"]
      - [0.22, "#3f4852"]
      - [0.45, "#8793a0"]
      - [0.70, "#c9d2da"]
      - [0.90, "#eef2f5"]
    interpolation: constant
    paint:
      - { tool: blur, range: [0.0, 1.0], sigma: 0.04 }
  gloss:
    stops: [[0.0, 0.0], [0.88, 0.0], [0.97, 1.0], [1.0, 1.0]]
    interpolation: smooth
  highlight:
    stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]]

layers:
  - name: body
    behavior: offset(silhouette, grooves, 0.5)
    color_map: steel
  - name: highlight
    # The same grooves stretch the highlight along the brushing direction.
    behavior: offset(specular(key), grooves, 0.25)
    value_map: gloss
    color_map: highlight
