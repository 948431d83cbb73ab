# Found by the random style generator (seed 103506): a few pixels next to a steep colour or
# value ramp missed the reference by more than 2/255 while the behavior was within about 1e-4:
# the driver's acos (off by up to 5e-5 on lavapipe) through a ramp of slope ~100. Passes since
# acos: exact became the float32-accurate fit (1ee1b34).
# scene: builtin:sphere 121 -59
stylc: 1
lights:
  key: { direction: [-0.19, 0.1, -0.72] }
params:
  curvature_scale: 2.521
maps:
  toon: { stops: [[0.139, 0.137]], paint: [{ tool: gradient, range: [0.631, 0.651], from: 0.347, to: 0.698 }, { tool: blur, range: [0.718, 0.923], sigma: 0.296 }, { tool: flat, range: [0.54, 0.807], value: 0.583 }] }
  tone2:
    stops: [[0.382, [0.923, 0.085, 0.467]], [0.405, "#58fb95"], [0.408, [0.885, 0.693, 0.473, 0.748]], [0.583, "#9693054b"], [0.743, [0.381, 0.675, 0.423]]]
    interpolation: smooth
  ramp: { stops: [[0.567, "#a969baff"], [0.665, "#8e1ec5"], [0.699, "#38c717b9"], [0.7, [0.761, 0.474, 0.491, 1]], [0.791, [0.367, 0.092, 0.561]]], interpolation: linear, resolution: 16 }
layers:
  - behavior: diffuse(key)
    value_map: toon
    color_map: tone2
    blend: screen
  - behavior: diffuse(key)
    color_map: tone2
