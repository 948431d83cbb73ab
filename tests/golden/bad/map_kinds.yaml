stylc: 1
maps:
  value: { stops: [[0, 0], [1, 1]] }
  color: { stops: [[0, "#000000"], [1, "#ffffff"]] }
  mixed: { stops: [[0, 0], [1, "#ffffff"]] }
layers:
  - behavior: map(silhouette, color)
  - behavior: silhouette
    color_map: value
  - behavior: silhouette
    value_map: color
