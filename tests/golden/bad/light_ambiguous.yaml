stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
  fill: { azimuth: -60, elevation: 10 }
  both: { azimuth: 1, elevation: 2, direction: [1, 0, 0] }
  half: { azimuth: 1 }
  zero: { direction: [0, 0, 0] }
layers:
  - behavior: diffuse * specular()
