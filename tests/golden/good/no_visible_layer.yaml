# No layer can show (one disabled, one at opacity 0): the shader still compiles and the image is
# transparent. Found by the random style generator (tests/stylegen, seeds 11, 72, 74).
stylc: 1
layers:
  - { behavior: silhouette, enabled: false }
  - { behavior: curvature, opacity: 0 }
