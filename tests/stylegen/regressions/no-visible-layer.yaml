# Fixed (commit bc66bad): a style in which no layer is both enabled and at opacity > 0 failed
# with "internal compiler error: the generated GLSL does not compile" ('stylc_output' : no
# matching overloaded function found); it must compile to a transparent image. Found by
# stylegen seeds 11, 72 (every layer disabled) and 74 (every layer at opacity 0).
# scene: builtin:torus -172 -21
stylc: 1
layers:
  - { behavior: silhouette, enabled: false }
  - { behavior: curvature, opacity: 0 }
