stylc: 1
layers:
  - behavior: [diffuse, 2
