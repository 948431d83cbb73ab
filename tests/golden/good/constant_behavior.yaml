# A behavior with no parametrization at all: reads only coverage.
stylc: 1
maps:
  tint: { stops: [[0, "#000000"], [1, "#3080ff"]] }
layers:
  - behavior: 0.5
    color_map: tint
