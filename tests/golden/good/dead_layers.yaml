# Layers that cannot show are removed with everything only they used.
stylc: 1
lights:
  key: { azimuth: 0, elevation: 30 }
  unused: { azimuth: 180, elevation: 0 }
params:
  thickness_range: 0.3
maps:
  opaque: { stops: [[0, "#000000"], [1, "#ff8040"]] }
  nothing: { stops: [[0, "#ff000000"], [1, "#00ff0000"]] }
layers:
  - name: buried
    behavior: curvature
  - name: base
    behavior: diffuse(key)
    color_map: opaque
  - name: off
    behavior: thickness
    enabled: false
  - name: zero
    behavior: specular(unused)
    opacity: 0
  - name: clear
    behavior: silhouette
    color_map: nothing
