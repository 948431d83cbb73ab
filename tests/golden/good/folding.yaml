# Constants fold, identity maps vanish, double inversions cancel.
stylc: 1
lights:
  sun: { direction: [0, 1, 0] }
maps:
  identity: { stops: [[0, 0], [0.5, 0.5], [1, 1]] }
  step: { stops: [[0, 0.2], [0.5, 0.2], [0.5, 0.9], [1, 0.9]] }
layers:
  - behavior: map(diffuse, identity) * 1 * invert(invert(silhouette)) * map(0.75, step)
    value_map: identity
  - behavior: screen(0, curvature, 0.5 * 0.5)
    blend: add
