stylc: 1
noise:
  cells: { type: cellular, frequency: 8, space: screen }
  strokes: { type: gradient, frequency: 30, space: screen, lic: { field: tangent } }
  grain: { type: gradient, frequency: 30, lacunarity: 3, space: screen }
  misspelt: { type: gradient, space: zoom }
layers:
  - behavior: diffuse
    perturb:
      - { texture: { noise: grain } }
