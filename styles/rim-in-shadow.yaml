# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: rim-in-shadow
description: warm diffuse plus a cool rim light only in the unlit part (RR-9225 fig. 15d)

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  skin:
    stops: [[0.0, "#20171c"], [0.42, "#4e3a3a"], [0.56, "#a47b66"], [1.0, "#f4dcc0"]]
    interpolation: smooth
  rim:
    # silhouette is 0 at grazing angles, 1 facing the camera: keep the outer band only.
    stops: [[0.0, 1.0], [0.25, 1.0], [0.55, 0.0], [1.0, 0.0]]
    interpolation: smooth
  unlit:
    # diffuse < 0.5 faces away from the key light.
    stops: [[0.0, 1.0], [0.40, 1.0], [0.50, 0.0], [1.0, 0.0]]
    interpolation: smooth
  cool:
    stops: [[0.0, "#5fa8ff00"], [1.0, "#8cc4ffff"]]

layers:
  - name: base
    behavior: diffuse(key)
    color_map: skin
  - name: rim
    behavior: map(silhouette, rim) * map(diffuse(key), unlit)
    color_map: cool
    blend: add
