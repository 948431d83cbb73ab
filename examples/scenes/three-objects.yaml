# A scene for stylrun (docs/scenes.md): a toon Suzanne and a steel box on a clay floor, one key
# light for the three styles, shadows cast between the objects.
#   stylrun --scene examples/scenes/three-objects.yaml -o out/scene.png
gltf: box-on-floor.gltf              # the floor (material Floor) and the box (material Box)
objects:                             # more meshes, placed: scale, then rotation (degrees about X, Y, Z), then translation
  - mesh: ../../../shared/meshes/suzanne.gltf
    material: Suzanne
    scale: 0.6
    rotation: [0, 10, 0]
    translation: [-0.26, -0.12, -2.38]
materials:
  Suzanne: ../../styles/toon-shadow.yaml
  Box: steel-prop.yaml
default: clay-floor.yaml             # every other material: here the floor
lights:
  key: { azimuth: -50, elevation: 35 }  # replaces each style's light named key
