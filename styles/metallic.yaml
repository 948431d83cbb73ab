# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: metallic
description: banded steel color map smoothed by a blur, on silhouette, plus a glossy highlight (RR-9225 fig. 15b)

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  steel:
    # Hard toon-like bands (dark rim -> bright centre), then blurred over the whole map:
    # the paper's "same color map, smoothed" that reads as a chrome-like reflection.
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
    # specular = 1 - angle(n, h) / pi: 0.95 is about 9 degrees from the highlight's centre.
    stops: [[0.0, 0.0], [0.90, 0.0], [0.975, 1.0], [1.0, 1.0]]
    interpolation: smooth
  highlight:
    stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]]

layers:
  - name: body
    behavior: silhouette
    color_map: steel
  - name: highlight
    behavior: specular(key)
    value_map: gloss
    color_map: highlight
