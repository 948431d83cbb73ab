stylc: 1
maps:
  m:
    stops: [[0, 0], [1, 1]]
    paint:
      - { tool: smear, range: [0, 1] }
      - { tool: flat, range: [0.6, 0.4], value: 0.5 }
      - { tool: flat, range: [0, 1] }
      - { tool: blur, range: [0, 1], sigma: 0 }
      - { tool: gradient, range: [0, 1], from: 0, to: "#ffffff" }
      - { range: [0, 1], value: 1 }
      - { tool: flat, range: [0, 1], value: 1, sigma: 2 }
layers:
  - behavior: map(silhouette, m)
