#!/usr/bin/env python3
"""Validates every style in a directory against docs/style-format.schema.json.

usage: validate_styles.py SCHEMA STYLES_DIR

Also checks that the schema itself is valid and that a few deliberately wrong
snippets are rejected, so a schema that accepts everything cannot pass.
Needs python3-jsonschema and python3-yaml (Debian 12).
"""
import json
import pathlib
import sys

try:
    import jsonschema
    import yaml
except ImportError as e:  # a clear message instead of a traceback
    sys.exit(f"validate_styles: missing Python module ({e.name}); "
             "install python3-jsonschema and python3-yaml")


class StyleLoader(yaml.SafeLoader):
    """SafeLoader without YAML 1.1 surprises: only true/false are booleans (YAML 1.2 core)."""


StyleLoader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.copy().items()
}
StyleLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool",
    __import__("re").compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"))


def load(text):
    return yaml.load(text, Loader=StyleLoader)


def errors_of(validator, doc):
    return sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))


def where(err):
    return "/".join(str(p) for p in err.absolute_path) or "(top level)"


# Each snippet must FAIL validation. (label, YAML text)
MUST_FAIL = [
    ("unknown top-level key", """
stylc: 1
colour: red
layers: [{ behavior: silhouette }]
"""),
    ("unknown layer key (typo)", """
stylc: 1
layers: [{ behavior: silhouette, colour_map: x }]
"""),
    ("opacity 1.5", """
stylc: 1
layers: [{ behavior: silhouette, opacity: 1.5 }]
"""),
    ("bad color string", """
stylc: 1
maps:
  m: { stops: [[0.0, "#12345"], [1.0, "#ffffff"]] }
layers: [{ behavior: silhouette, color_map: m }]
"""),
    ("unquoted color (a YAML comment: null)", """
stylc: 1
maps:
  m:
    stops: [[0.0, #ff0000
      ], [1.0, "#ffffff"]]
layers: [{ behavior: silhouette, color_map: m }]
"""),
    ("color component above 1", """
stylc: 1
maps:
  m: { stops: [[0.0, [1.0, 2.0, 0.0]], [1.0, [1.0, 1.0, 1.0]]] }
layers: [{ behavior: silhouette, color_map: m }]
"""),
    ("mixed value and color stops", """
stylc: 1
maps:
  m: { stops: [[0.0, 0.5], [1.0, "#ffffff"]] }
layers: [{ behavior: silhouette }]
"""),
    ("stop position outside [0, 1]", """
stylc: 1
maps:
  m: { stops: [[0.0, 0.0], [1.2, 1.0]] }
layers: [{ behavior: silhouette }]
"""),
    ("map with both stops and image", """
stylc: 1
maps:
  m: { stops: [[0.0, 0.0], [1.0, 1.0]], image: ramp.png }
layers: [{ behavior: silhouette }]
"""),
    ("resolution 1", """
stylc: 1
maps:
  m: { stops: [[0.0, 0.0], [1.0, 1.0]], resolution: 1 }
layers: [{ behavior: silhouette }]
"""),
    ("flat paint without value", """
stylc: 1
maps:
  m: { stops: [[0.0, 0.0], [1.0, 1.0]], paint: [{ tool: flat, range: [0.1, 0.2] }] }
layers: [{ behavior: silhouette }]
"""),
    ("blur with a gradient's keys", """
stylc: 1
maps:
  m: { stops: [[0.0, 0.0], [1.0, 1.0]], paint: [{ tool: blur, range: [0.1, 0.2], sigma: 0.1, from: 0.0 }] }
layers: [{ behavior: silhouette }]
"""),
    ("light with both angles and direction", """
stylc: 1
lights:
  key: { azimuth: 35, elevation: 40, direction: [0, 1, 0] }
layers: [{ behavior: diffuse }]
"""),
    ("zero light direction", """
stylc: 1
lights:
  key: { direction: [0, 0.0, 0] }
layers: [{ behavior: diffuse }]
"""),
    ("unknown blend mode", """
stylc: 1
layers: [{ behavior: silhouette, blend: darken }]
"""),
    ("empty layer list", """
stylc: 1
layers: []
"""),
    ("missing version", """
layers: [{ behavior: silhouette }]
"""),
    ("unknown param", """
stylc: 1
params: { curvature_scal: 2 }
layers: [{ behavior: silhouette }]
"""),
    ("negative curvature_scale", """
stylc: 1
params: { curvature_scale: -1 }
layers: [{ behavior: silhouette }]
"""),
    ("quality knob out of range", """
stylc: 1
quality: { map_resolution: 8 }
layers: [{ behavior: silhouette }]
"""),
    ("bad atlas_format", """
stylc: 1
quality: { atlas_format: rgba8 }
layers: [{ behavior: silhouette }]
"""),
    ("noise octaves 0", """
stylc: 1
noise:
  n: { type: gradient, frequency: 4, octaves: 0 }
layers: [{ behavior: silhouette }]
"""),
    ("lic rotate 45", """
stylc: 1
noise:
  n: { type: gradient, frequency: 4, lic: { field: gradient, rotate: 45, length: 8, steps: 8 } }
layers: [{ behavior: silhouette }]
"""),
    ("contour_width 0", """
stylc: 1
params: { contour_width: 0 }
layers: [{ behavior: contour }]
"""),
    ("contour_width above 256", """
stylc: 1
params: { contour_width: 300 }
layers: [{ behavior: contour }]
"""),
    ("extend 0", """
stylc: 1
layers: [{ behavior: outside, extend: 0 }]
"""),
    ("extend above 256", """
stylc: 1
layers: [{ behavior: outside, extend: 257 }]
"""),
    ("distance_max below 1", """
stylc: 1
quality: { distance_max: 0.5 }
layers: [{ behavior: contour }]
"""),
    ("distance_max above 1080", """
stylc: 1
quality: { distance_max: 2000 }
layers: [{ behavior: contour }]
"""),
    ("unknown distance_passes", """
stylc: 1
quality: { distance_passes: jfa+2 }
layers: [{ behavior: contour }]
"""),
    ("unknown distance_resolution", """
stylc: 1
quality: { distance_resolution: quarter }
layers: [{ behavior: sculpt }]
"""),
    ("perturb entry with two operations", """
stylc: 1
noise:
  n: { type: cellular, frequency: 4 }
layers:
  - behavior: silhouette
    perturb: [{ offset: { noise: n, scale: 0.2 }, texture: { noise: n } }]
"""),
]

# Each snippet must PASS: corners of the format that the example styles do not reach.
MUST_PASS = [
    ("the complete example of the format contract (spec/style-format-v1.md)", """
stylc: 1                         # format version, required
name: rim-in-shadow              # optional; defaults to the file's stem
description: orange diffuse, cyan edge light in the unlit part (RR-9225 fig. 16)

lights:                          # directional lights, world space, by name
  key:  { azimuth: 35, elevation: 40 }      # degrees, see "Spaces"
  fill: { direction: [-1.0, 0.3, 0.5] }     # or a vector toward the light (normalized)

params:                          # global parameters, become uniforms with these defaults
  curvature_scale: 8.0           # s in p_curvature = 0.5 (1 + tanh(s * kappa)), default 1
  thickness_range: 0.5           # scene distance that maps to p_thickness = 1, default 1

maps:                            # named 1D maps; numbers -> value map, colors -> color map
  toon:
    stops: [[0.0, 0.0], [0.48, 0.0], [0.52, 1.0], [1.0, 1.0]]
  edge:
    stops: [[0.0, 0.0], [0.6, 0.0], [0.8, 1.0], [1.0, 1.0]]
    interpolation: smooth        # linear (default) | smooth | constant
  shadow:
    stops: [[0.0, 1.0], [0.5, 1.0], [0.55, 0.0], [1.0, 0.0]]
  orange:
    stops: [[0.0, "#3a1c0b"], [1.0, "#ff9a3c"]]
    resolution: 256              # texels when baked, default 256, allowed 2..16384
    paint:                       # the painting tools of RR-9225 sec. 8, applied in order
      - { tool: flat,     range: [0.45, 0.55], value: "#ff6a2a" }
      - { tool: gradient, range: [0.00, 0.20], from: "#000000", to: "#3a1c0b" }
      - { tool: blur,     range: [0.30, 0.70], sigma: 0.03 }
  cyan:
    stops: [[0.0, [0.0, 0.9, 1.0, 0.0]], [1.0, [0.0, 0.9, 1.0, 1.0]]]   # RGBA floats
  ramp:
    image: ramps/skin.png        # one row of an image file, path relative to this file
    row: 0                       # default 0

layers:                          # bottom to top
  - name: base
    behavior: diffuse(key)       # a behavior expression, see below
    color_map: orange
  - name: rim
    behavior: screen(map(silhouette, edge), curvature) * map(diffuse(key), shadow)
    color_map: cyan
    blend: screen                # normal (default) | multiply | screen | overlay | add
    opacity: 0.9                 # default 1
"""),
    ("noise and lic keys left to their defaults", """
stylc: 1
noise:
  n: { type: cellular }
  strokes: { type: gradient, lic: { field: tangent } }
layers:
  - behavior: texture(silhouette, strokes)
    perturb: [{ offset: { noise: n, scale: -0.5 } }]
"""),
    ("noise, lic, perturb, quality, image map", """
stylc: 1
lights:
  key: { direction: [-1.0, 0.3, 0.5], intensity: 2 }
params: { curvature_scale: 8, thickness_range: 0.5 }
maps:
  ramp: { image: ramps/skin.png, row: 3, resolution: 16384 }
  v: { stops: [[0.5, 0.25]], interpolation: constant }
noise:
  grain:   { type: gradient, frequency: 8, octaves: 3, lacunarity: 2.0, gain: 0.5, amplitude: 1.0, seed: 7 }
  scales:  { type: cellular, frequency: 12, regularity: 0.5, seed: -3 }
  strokes:
    type: gradient
    frequency: 60
    lic: { field: gradient, rotate: 90, length: 16, steps: 24 }
quality:
  map_resolution: 4096
  atlas_format: float32
  acos: approx
  acos_degree: 7
  precision: medium
  noise_octaves_max: 16
  lic_steps_scale: 4
layers:
  - behavior: offset(diffuse, grain, 0.3) * texture(silhouette, scales)
    perturb: [{ offset: { noise: grain, scale: 0.2 } }, { texture: { noise: strokes } }]
    value_map: v
    color_map: ramp
    blend: overlay
    opacity: 0
    enabled: false
  - behavior: 0.5
"""),
]


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: validate_styles.py SCHEMA STYLES_DIR")
    schema_path, styles_dir = pathlib.Path(argv[1]), pathlib.Path(argv[2])
    schema = json.loads(schema_path.read_text(encoding="utf-8"))
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    validator = cls(schema)

    failures = []
    styles = sorted(list(styles_dir.glob("*.yaml")) + list(styles_dir.glob("*.yml")))
    if not styles:
        failures.append(f"no style files found in {styles_dir}")
    for path in styles:
        try:
            doc = load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError as e:
            failures.append(f"{path}: not valid YAML: {e}")
            continue
        for err in errors_of(validator, doc):
            failures.append(f"{path}: {where(err)}: {err.message}")

    for label, text in MUST_FAIL:
        if not errors_of(validator, load(text)):
            failures.append(f"schema accepts a wrong snippet: {label}")
    for label, text in MUST_PASS:
        for err in errors_of(validator, load(text)):
            failures.append(f"schema rejects a valid snippet ({label}): {where(err)}: {err.message}")

    if failures:
        print("\n".join(failures), file=sys.stderr)
        print(f"validate_styles: {len(failures)} problem(s)", file=sys.stderr)
        return 1
    print(f"validate_styles: {len(styles)} styles valid; "
          f"{len(MUST_FAIL)} wrong snippets rejected, {len(MUST_PASS)} corner cases accepted")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
