# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: gooch
description: Gooch-like cool-to-warm diffuse with a white highlight and dark outline (technical illustration)

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  cool_warm:
    # Linear (default) interpolation between a blue and a yellow: the midtones go
    # desaturated, which is the Gooch look. No black: shape reads through hue.
    stops: [[0.0, "#2f3fae"], [1.0, "#f2cf5b"]]
  highlight:
    stops: [[0.0, 0.0], [0.955, 0.0], [0.975, 1.0], [1.0, 1.0]]
  white:
    stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]]
  outline:
    # silhouette below ~0.1 (normals nearly perpendicular to the view) becomes ink
    stops: [[0.0, 1.0], [0.08, 1.0], [0.14, 0.0], [1.0, 0.0]]
  ink:
    stops: [[0.0, "#10121a00"], [1.0, "#10121aff"]]

layers:
  - name: tone
    behavior: diffuse(key)
    color_map: cool_warm
  - name: highlight
    behavior: specular(key)
    value_map: highlight
    color_map: white
  - name: outline
    behavior: silhouette
    value_map: outline
    color_map: ink
