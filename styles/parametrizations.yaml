# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: parametrizations
description: the base parametrizations shown as grey, enable one layer at a time (RR-9225 fig. 10)

lights:
  key: { azimuth: 35, elevation: 40 }

params:
  curvature_scale: 0.1        # the default 1 saturates every convex form to white
  thickness_range: 1.0

# No maps: a layer without color_map shows its value v as (v, v, v, 1).
layers:
  - { name: diffuse,    behavior: diffuse(key),  enabled: false }
  - { name: specular,   behavior: specular(key), enabled: false }
  - { name: silhouette, behavior: silhouette,    enabled: false }
  - { name: curvature,  behavior: curvature }
  - { name: thickness,  behavior: thickness,     enabled: false }
