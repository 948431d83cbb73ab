stylc: 1
maps:
  order: { stops: [[0, 0], [0.6, 1], [0.4, 1]] }
  shape: { stops: [[0, 0], [0.5], 7] }
  empty: { stops: [] }
  colors: { stops: [[0, "#12345"], [1, [0.1, 0.2]], [1, "red"]] }
layers:
  - behavior: silhouette
