# Found by the random style generator (seed 103038, minimized): a few pixels next to a steep colour or
# value ramp missed the reference by more than 2/255 while the behavior was within about 1e-4:
# the driver's acos (off by up to 5e-5 on lavapipe) through a ramp of slope ~100. Passes since
# acos: exact became the float32-accurate fit (1ee1b34).
# scene: builtin:sphere 126 12
stylc: 1
maps:
  m_1:
    stops: [[0, 0.951], [0.069, 0.76], [0.306, 0.912], [0.396, 0.814], [1, 0.416]]
    paint: [{ tool: blur, range: [0.753, 0.783], sigma: 0.009 }, { tool: blur, range: [0.514, 0.967], sigma: 0.223 }]
  ramp: { stops: [[0.317, "#3847f8"], [0.371, "#b5b51dff"], [0.433, [0.094, 0.132, 0.107, 1]], [0.496, "#e901d4ff"], [0.496, [0.565, 0.288, 0.813]], [0.953, [0.717, 0.036, 0.749]]], interpolation: linear, paint: [{ tool: flat, range: [0.059, 0.715], value: "#4ad26619" }] }
layers:
  - { behavior: "silhouette", value_map: m_1, color_map: ramp, blend: add }
