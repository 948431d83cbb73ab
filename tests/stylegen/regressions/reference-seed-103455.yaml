# Found by the random style generator (seed 103455): a few pixels next to a steep colour or
# value ramp missed the reference by more than 2/255 while the behavior was within about 1e-4:
# the driver's acos (off by up to 5e-5 on lavapipe) through a ramp of slope ~100. Passes since
# acos: exact became the float32-accurate fit (1ee1b34).
# scene: builtin:sphere -121 57
stylc: 1
lights:
  L3: { azimuth: 105.7, elevation: -77.7 }
params:
  curvature_scale: 4.958
  thickness_range: 0.525
maps:
  toon: { stops: [[0.216, 0.143], [0.242, 0], [0.322, 0.32], [0.547, 1], [0.826, 0.038], [0.984, 0.95]], resolution: 1000 }
  gloss:
    stops: [[0.121, "#2f5fb73b"], [0.384, "#8bbb37ff"]]
    interpolation: constant
    paint: [{ tool: flat, range: [0.279, 0.946], value: [0.465, 0.083, 0.909] }, { tool: gradient, range: [0.576, 0.744], from: "#363ea7", to: [0.999, 0.802, 0.625, 0.513] }]
noise:
  n-1: { type: gradient, frequency: 1.18, octaves: 1 }
  grain: { type: cellular, frequency: 31.36, amplitude: 1.53, regularity: 0.8 }
quality:
  map_resolution: 4096
  atlas_format: float32
  acos_degree: 4
  precision: medium
  noise_octaves_max: 15
  lic_steps_scale: 0.5
layers:
  - { behavior: "map(diffuse(L3), toon) * diffuse(L3) * (multiply(curvature))", value_map: toon, color_map: gloss, opacity: 0.96 }
  - { behavior: "map(map(invert(specular), toon), toon)", color_map: gloss, enabled: false }
  - name: "layer 2"
    behavior: map(offset(texture(silhouette(), n-1), grain, 0.68), toon)
    blend: screen
    opacity: 0.904
  - { behavior: "silhouette", value_map: toon, color_map: gloss }
