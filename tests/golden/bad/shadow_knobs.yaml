stylc: 1
lights: { key: { azimuth: 30, elevation: 40 } }
quality: { shadow_resolution: 16384, shadow_bias: -1, shadow_filter: pcf7 }
layers:
  - behavior: shadow(key)
  - behavior: shadow(rim)
