# Found by the random style generator (seed 103534): a few pixels next to a steep colour or
# value ramp missed the reference by more than 2/255 while the behavior was within about 1e-4:
# the driver's acos (off by up to 5e-5 on lavapipe) through a ramp of slope ~100. Passes since
# acos: exact became the float32-accurate fit (1ee1b34).
# scene: builtin:sphere 155 -50
stylc: 1
name: "gen-style 16903"
lights:
  key: { azimuth: -176.2, elevation: 0, intensity: 1.17 }
params:
  curvature_scale: 1.153
  thickness_range: 3.151
maps:
  gloss: { stops: [[0.182, 0.531], [0.306, 0.244], [0.394, 0], [0.609, 0.806], [0.69, 1], [0.949, 1]], interpolation: linear, paint: [{ tool: flat, range: [0.694, 0.828], value: 0.068 }, { tool: gradient, range: [0.35, 0.553], from: 0.482, to: 0.152 }] }
  tone2: { stops: [[0.223, [0.403, 0.793, 0.18]], [0.755, [0.742, 0.774, 0.441]]], interpolation: linear, paint: [{ tool: gradient, range: [0.522, 0.851], from: [0.298, 0.04, 0.811], to: [0.433, 0.665, 0.187] }, { tool: gradient, range: [0.059, 0.739], from: [0.271, 0.838, 0.958], to: [0.995, 0.834, 0.31] }, { tool: gradient, range: [0.775, 0.902], from: "#e4c802", to: [0.611, 0.154, 0.359] }] }
layers:
  - behavior: curvature
    blend: normal
  - { behavior: "map(map(silhouette(), gloss), gloss)", value_map: gloss, blend: normal }
