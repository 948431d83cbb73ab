# Issue #30's measurement (docs/fit.md, "Layered styles"): a soft diffuse base, a white highlight
# added, a warm highlight screened at 0.75 opacity, two lights.
stylc: 1
name: layered
lights:
  key:    { azimuth: 35, elevation: 40 }
  kicker: { azimuth: -115, elevation: 20 }
maps:
  soft:
    stops: [[0.0, "#2a3350"], [0.5, "#6d7fa6"], [1.0, "#c9d4ea"]]
    interpolation: smooth
  hot:
    stops: [[0.0, 0.0], [0.88, 0.0], [0.96, 1.0], [1.0, 1.0]]
    interpolation: smooth
  white:
    stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]]
  warm_lobe:
    stops: [[0.0, 0.0], [0.80, 0.0], [0.93, 1.0], [1.0, 1.0]]
    interpolation: smooth
  warm:
    stops: [[0.0, "#ffb04000"], [1.0, "#ffb040ff"]]
layers:
  - name: base
    behavior: diffuse(key)
    color_map: soft
  - name: highlight
    behavior: map(specular(key), hot)
    color_map: white
    blend: add
  - name: warm_highlight
    behavior: map(specular(kicker), warm_lobe)
    color_map: warm
    blend: screen
    opacity: 0.75
