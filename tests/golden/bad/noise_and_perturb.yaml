stylc: 1
noise:
  a: { type: perlin, frequency: 0 }
  b: { type: cellular, regularity: 2, octaves: 3 }
  c: { frequency: 3 }
  d: { type: gradient, lic: { field: normal, rotate: 45, length: 0, steps: 100 } }
layers:
  - behavior: silhouette
    perturb:
      - { offset: { noise: a } }
      - { texture: { noise: zz } }
      - { smear: { noise: a } }
      - just a string
