# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: two-lights
description: glossy plastic, two highlights bound to two different lights (RR-9225 fig. 15e)

lights:
  key:    { azimuth: 35, elevation: 40 }     # warm key, upper right
  kicker: { azimuth: -115, elevation: 20 }   # cool kicker from behind left

maps:
  plastic:
    stops: [[0.0, "#14080a"], [0.45, "#5a1016"], [0.75, "#b3262b"], [1.0, "#ef5a4c"]]
    interpolation: smooth
  gloss:
    stops: [[0.0, 0.0], [0.90, 0.0], [0.97, 1.0], [1.0, 1.0]]
    interpolation: smooth
  gloss_wide:
    # the kicker's highlight sits near the silhouette where it stretches: a wider lobe
    stops: [[0.0, 0.0], [0.84, 0.0], [0.95, 1.0], [1.0, 1.0]]
    interpolation: smooth
  warm_white:
    stops: [[0.0, "#fff3e000"], [1.0, "#fff3e0ff"]]
  cool_blue:
    stops: [[0.0, "#9fd0ff00"], [1.0, "#9fd0ffff"]]

layers:
  - name: base
    behavior: diffuse(key)
    color_map: plastic
  - name: key_highlight
    behavior: map(specular(key), gloss)
    color_map: warm_white
    blend: screen
  - name: kicker_highlight
    behavior: map(specular(kicker), gloss_wide)
    color_map: cool_blue
    blend: screen
    opacity: 0.85
