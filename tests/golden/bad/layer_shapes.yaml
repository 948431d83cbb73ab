stylc: 1
layers:
  - just a string
  - [a, list]
  - { name: ok, behavior: silhouette }
  - { name: no-behavior }
