# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: clay
description: sculpting-clay look exercising every blend mode, opacity, value_map, gradient and blur paint, and a grey layer

lights:
  key: { azimuth: 35, elevation: 40 }

params:
  curvature_scale: 0.1        # see edge-light.yaml

maps:
  clay:
    # a crisp terminator in the stops, softened by the blur; the far side
    # gets a painted gradient into deep occlusion
    stops: [[0.0, "#3b2a24"], [0.48, "#6e4a3c"], [0.52, "#b07f63"], [1.0, "#efd3b8"]]
    resolution: 512
    paint:
      - { tool: gradient, range: [0.0, 0.3], from: "#1a1210", to: "#3b2a24" }
      - { tool: blur, range: [0.35, 0.65], sigma: 0.035 }
  cavity:
    # curvature < 0.5 is concave: darken creases, leave flat and convex parts at 1
    stops: [[0.0, 0.35], [0.45, 1.0], [1.0, 1.0]]
    interpolation: smooth
  facing_tint:
    # used with overlay: mid grey is neutral, cooler at the rim, warmer facing the camera
    stops: [[0.0, "#4d6aa8ff"], [0.5, "#808080ff"], [1.0, "#c49a72ff"]]
  sheen:
    stops: [[0.0, 0.0], [0.86, 0.0], [0.97, 1.0], [1.0, 1.0]]
    interpolation: smooth
  sheen_color:
    stops: [[0.0, "#fff0e000"], [1.0, "#fff0e0ff"]]

layers:
  - name: base
    behavior: diffuse(key)
    color_map: clay
  - name: cavity
    behavior: curvature
    value_map: cavity            # no color_map: grey (v, v, v, 1), multiplied in
    blend: multiply
    opacity: 0.6
  - name: tint
    behavior: silhouette
    color_map: facing_tint
    blend: overlay
    opacity: 0.35
  - name: sheen
    behavior: specular(key)
    value_map: sheen
    color_map: sheen_color
    blend: add
    opacity: 0.5
