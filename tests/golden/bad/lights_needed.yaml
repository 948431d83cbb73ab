stylc: 1
layers:
  - behavior: diffuse
  - behavior: specular(key)
