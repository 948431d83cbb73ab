# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: sculptural-light
description: Hogarth's sculptural light, each part shaded as if the light fell on its centre line, whatever the lights and the view (RR-9225 sec. 10.1)

maps:
  marble:
    stops: [[0.0, "#3a2f2a"], [0.35, "#8c7563"], [0.75, "#d9c3a5"], [1.0, "#f6ead7"]]
    interpolation: smooth

layers:
  - name: form
    behavior: sculpt
    color_map: marble
