stylc: 1
maps:
  m: { stops: [[0, 0]] }
  m: { stops: [[1, 1]] }
layers:
  - name: a
    behavior: silhouette
    behavior: curvature
  - name: a
    behavior: silhouette
