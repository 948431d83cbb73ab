stylc: 1
params: { curvature_scale: .inf, thickness_range: .nan }
lights:
  key: { direction: [-.inf, 0, 1] }
maps:
  m: { stops: [[.NaN, 0], [1, 1e400]] }
layers:
  - behavior: map(curvature, m) * 1e999
  - behavior: thickness * nan
