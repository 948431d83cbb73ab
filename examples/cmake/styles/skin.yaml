stylc: 1
name: skin
lights:
  key: { azimuth: 20, elevation: 30 }
maps:
  skin: { image: ../ramps/skin.png }
layers:
  - { name: base, behavior: diffuse(key), color_map: skin }
