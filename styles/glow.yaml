# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: glow
description: a halo beyond the silhouette, warm where it comes from the lit side and cool from the unlit side (RR-9225 sec. 10.1)

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  body:
    stops: [[0.0, "#233a5e"], [0.5, "#3d6aa6"], [1.0, "#a8d8ff"]]
  # 1 at the silhouette, 0 at the layer's extend beyond it.
  fade:
    stops: [[0.0, 1.0], [1.0, 0.0]]
    interpolation: smooth
  lit:
    stops: [[0.0, 0.0], [0.5, 0.0], [0.6, 1.0], [1.0, 1.0]]
  unlit:
    stops: [[0.0, 1.0], [0.45, 1.0], [0.5, 0.0], [1.0, 0.0]]
  # The glow's strength is its alpha: transparent where the behavior is 0.
  warm:
    stops: [[0.0, "#ff8a3000"], [1.0, "#ffe9a8ff"]]
  cool:
    stops: [[0.0, "#5a3cff00"], [1.0, "#9f8cffc0"]]

layers:
  # The halos first: the body, opaque on the object, hides the part of them drawn there.
  # Beyond the silhouette `diffuse(key)` is the nearest contour point's, so each halo comes from
  # its side of the terminator.
  - name: warm-glow
    behavior: map(outside, fade) * map(diffuse(key), lit)
    color_map: warm
    extend: 24
  - name: cool-glow
    behavior: map(outside, fade) * map(diffuse(key), unlit)
    color_map: cool
    extend: 16
  - name: body
    behavior: diffuse(key)
    color_map: body
