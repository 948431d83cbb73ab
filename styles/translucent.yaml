# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: translucent
description: jade-like translucency from thickness, thin parts glow (RR-9225 fig. 15c)

lights:
  key: { azimuth: 35, elevation: 40 }

params:
  # Scene units: set to roughly the depth of the object's thick parts.
  thickness_range: 1.0

maps:
  jade:
    # thickness 0 (thin, light passes) is pale and bright; thick parts sink into deep green.
    stops: [[0.0, "#e4ffd8"], [0.3, "#86d6a0"], [0.7, "#2b7a57"], [1.0, "#0c3526"]]
    interpolation: smooth
  form:
    # a soft wrap-around diffuse used as a grey multiplier, only to keep some shape
    stops: [[0.0, 0.62], [0.5, 0.82], [1.0, 1.0]]
  glint:
    stops: [[0.0, 0.0], [0.95, 0.0], [0.985, 1.0], [1.0, 1.0]]
    interpolation: smooth
  white:
    stops: [[0.0, [1.0, 1.0, 1.0, 0.0]], [1.0, [1.0, 1.0, 1.0, 1.0]]]

layers:
  - name: body
    behavior: thickness
    color_map: jade
  - name: form
    behavior: diffuse(key)
    value_map: form          # no color_map: grey (v, v, v, 1)
    blend: multiply
    opacity: 0.7
  - name: glint
    behavior: specular(key)
    value_map: glint
    color_map: white
    blend: add
    opacity: 0.8
