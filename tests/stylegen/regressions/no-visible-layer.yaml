# known-bug: a style in which no layer is both enabled and at opacity > 0 fails with "internal
# compiler error: the generated GLSL does not compile" ('stylc_output' : no matching overloaded
# function found; a float assigned to the vec4 output). The format allows it (1 to 64 layers,
# each may be disabled or transparent); the image should be transparent. Found by stylegen seeds
# 11, 72 (every layer disabled) and 74 (every layer at opacity 0).
# scene: builtin:torus -172 -21
stylc: 1
layers:
  - { behavior: silhouette, enabled: false }
  - { behavior: curvature, opacity: 0 }
