# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: woven
description: diffuse textured by two perpendicular oriented noises along its gradient (RR-9225 fig. 15g)

lights:
  key: { azimuth: 80, elevation: 30 }

noise:
  # Both smear the same kind of fine noise, one along the diffuse gradient (across the
  # terminator), one turned 90 degrees (along the isolines): a woven, fabric-like texture
  # that follows the shading.
  warp: { type: gradient, frequency: 78, amplitude: 1.6, seed: 1, lic: { field: gradient, length: 14, steps: 12 } }
  weft: { type: gradient, frequency: 78, amplitude: 1.6, seed: 2, lic: { field: gradient, rotate: 90, length: 14, steps: 12 } }

maps:
  cloth:
    stops: [[0.0, "#1c2338"], [0.35, "#3a4f7a"], [0.7, "#8fa7c9"], [1.0, "#e3ebf5"]]
    interpolation: smooth

layers:
  - name: cloth
    behavior: screen(texture(diffuse, warp), texture(diffuse, weft))
    color_map: cloth
