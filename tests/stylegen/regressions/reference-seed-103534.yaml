# known-bug: the final image (or a layer) misses the CPU reference by more than 2/255 on a few
# pixels next to a steep colour/value ramp (not on a step: validate's ±1e-4 step bias does not
# cover it). Found by the stylegen long run, seed 103534; not minimized further yet.
# Failed with the tree of 17:47 and of 18:29; passes with the working tree of 18:36, which holds
# other helpers' uncommitted compiler edits: move it to the fixed cases once those land.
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
