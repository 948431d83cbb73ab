stylc: 1
lights:
  key: { azimuth: 35, elevation: 95, intensity: -1 }
params: { curvature_scale: 0, thickness_range: -2 }
quality: { map_resolution: 8, acos_degree: 9, noise_octaves_max: 0, lic_steps_scale: 5 }
maps:
  a: { stops: [[-0.5, 0], [1.5, 2]] }
  b: { stops: [[0, [1.2, 0, 0]], [1, "#ffffff"]], resolution: 1 }
  c: { stops: [[0, 0]], resolution: 100000 }
layers:
  - behavior: map(silhouette, a) * 1.5
    opacity: 1.01
  - behavior: silhouette
    color_map: b
