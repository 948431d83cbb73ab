# yaml-language-server: $schema=../../docs/style-format.schema.json
stylc: 1
name: steel-prop
description: styles/metallic.yaml's banded steel and highlight for a scene's prop, the highlight put out in cast shadows (docs/scenes.md)

lights:
  key: { azimuth: 35, elevation: 40 }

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
    stops: [[0.0, 0.0], [0.90, 0.0], [0.975, 1.0], [1.0, 1.0]]
    interpolation: smooth
  highlight:
    stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]]

layers:
  - name: body
    behavior: multiply(silhouette, screen(diffuse(key), 0.6))
    color_map: steel
  - name: highlight
    behavior: multiply(specular(key), shadow(key))
    value_map: gloss
    color_map: highlight
