# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: cel
description: three-band cel shading with a hard highlight and ink outline

lights:
  key: { azimuth: 35, elevation: 40 }

maps:
  bands:
    # constant: each stop holds until the next one -> shadow / midtone / light
    stops: [[0.0, "#2f4858"], [0.5, "#33658a"], [0.8, "#86bbd8"]]
    interpolation: constant
  spot:
    stops: [[0.0, 0.0], [0.965, 1.0]]
    interpolation: constant
  white:
    stops: [[0.0, "#ffffff00"], [1.0, "#f4fbffff"]]
  outline:
    # two stops at one position: a hard step (linear interpolation elsewhere)
    stops: [[0.0, 1.0], [0.12, 1.0], [0.12, 0.0], [1.0, 0.0]]
  ink:
    stops: [[0.0, "#1b1b2f00"], [1.0, "#1b1b2fff"]]

layers:
  - name: bands
    behavior: diffuse(key)
    color_map: bands
  - name: highlight
    behavior: specular(key)
    value_map: spot
    color_map: white
  - name: outline
    behavior: silhouette
    value_map: outline
    color_map: ink
