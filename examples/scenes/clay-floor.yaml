# yaml-language-server: $schema=../../docs/style-format.schema.json
stylc: 1
name: clay-floor
description: a matte clay ground for scenes (docs/scenes.md); what stands on it casts shadows into a cool shadow tone

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  clay:
    stops: [[0.0, "#5b4a44"], [0.5, "#a98f7c"], [1.0, "#e6d2bd"]]
    interpolation: smooth
  shade:
    # lit (1) leaves the clay as it is; in a cast shadow (0) it turns to a cool, darker tone
    stops: [[0.0, "#6f7a99"], [1.0, "#ffffff"]]

layers:
  - name: base
    behavior: diffuse(key)
    color_map: clay
  - name: cast
    behavior: shadow(key)
    color_map: shade
    blend: multiply
