#!/usr/bin/env python3
"""Validates the manifest of every example style, compiled for every target in both modes (deferred
only for a style with a layer drawn beyond the silhouette, which forward mode must refuse), against
docs/manifest.schema.json; and checks that edited manifests the schema must refuse are refused
(another target's binding keys, a missing field, an unknown language, a binding out of range),
so a schema that accepts everything cannot pass.

usage: validate_manifests.py SCHEMA STYLC STYLES_DIR
Needs python3-jsonschema and python3-yaml (Debian 12).
"""
import copy
import json
import pathlib
import subprocess
import sys
import tempfile

try:
    import jsonschema
    import yaml
except ImportError as e:
    sys.exit(f"validate_manifests: missing Python module ({e.name}); install python3-jsonschema and python3-yaml")

schema_path, stylc, styles_dir = sys.argv[1:4]
schema = json.load(open(schema_path))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
targets = subprocess.run([stylc, "--targets"], capture_output=True, text=True, check=True).stdout.split("\n")
targets = [line.split()[0] for line in targets if line.strip()]
assert set(targets) == {"glsl", "spirv", "glsl330", "essl300", "hlsl", "msl", "godot"}, targets
# godot takes only a forward material with no prepass: the styles that need one are refused (with
# a located error, compiler/tests), the others are checked here.
material_only = {"godot"}


def extends(path):
    """A layer drawn beyond the silhouette: the format allows it in deferred mode only."""
    return any("extend" in layer for layer in yaml.safe_load(open(path)).get("layers", []))


def shadows(path):
    """A layer reading shadow(L): a prepass draws its map (docs/style-format.md, "Cast shadows")."""
    return any("shadow(" in str(layer.get("behavior", "")) for layer in yaml.safe_load(open(path)).get("layers", []))


failures = 0
manifests = {}
all_styles = sorted(str(p) for p in pathlib.Path(styles_dir).glob("*.yaml"))
extending = [p for p in all_styles if extends(p)]
shadowing = [p for p in all_styles if shadows(p)]
with tempfile.TemporaryDirectory() as tmp:
    # A forward material does not reach beyond the silhouette: each such style is refused, located.
    for style in extending:
        r = subprocess.run([stylc, style, "--mode", "forward", "--out-dir", tmp], capture_output=True, text=True)
        if r.returncode != 1 or f"{style}:" not in r.stderr or "beyond the silhouette ('extend')" not in r.stderr:
            failures += 1
            print(f"{style} in forward mode: want exit 1 and a located 'extend' error, got {r.returncode}:\n{r.stderr}")
    # A forward material without prepasses cannot read a shadow map: refused, located, naming the flag.
    for style in shadowing:
        r = subprocess.run([stylc, style, "--mode", "forward", "--no-prepass", "--out-dir", tmp], capture_output=True, text=True)
        if r.returncode != 1 or f"{style}:" not in r.stderr or "reads shadow(L)" not in r.stderr or "--no-prepass" not in r.stderr:
            failures += 1
            print(f"{style} forward with --no-prepass: want exit 1 and a located shadow(L) error, got {r.returncode}:\n{r.stderr}")
    for target in targets:
        for mode in ("forward",) if target in material_only else ("deferred", "forward"):
            out = pathlib.Path(tmp) / target / mode
            out.mkdir(parents=True)
            styles = [p for p in all_styles if mode == "deferred" or p not in extending]
            # A style the target refuses writes nothing; the others are written (exit status 1).
            subprocess.run([stylc, *styles, "--target", target, "--mode", mode, "--out-dir", str(out)],
                           check=target not in material_only, capture_output=target in material_only)
            for m in sorted(out.glob("*.json")):
                doc = json.load(open(m))
                manifests[(target, m.stem if mode == "deferred" else m.stem + ":forward")] = doc
                for err in validator.iter_errors(doc):
                    failures += 1
                    print(f"{target} {mode} {m.name}: {'/'.join(map(str, err.absolute_path)) or '(top)'}: {err.message}")
print(f"{len(manifests)} manifests ({len(targets)} targets, 2 modes) checked against {schema_path}")
assert len(manifests) >= 6 * 2 * 10, "too few manifests: the loop checked nothing"
assert manifests[("hlsl", "edge-light:forward")]["passes"][0]["varyings"][0]["semantic"] == "TEXCOORD0"
assert sum(1 for (t, _) in manifests if t == "godot") >= 10, "too few Godot manifests"
assert manifests[("godot", "toon:forward")]["passes"][0]["varyings"][0]["godot"] == "NORMAL"
# A forward material that reads shadow(L) draws its map first, a mesh pass from the light.
assert [(p["role"], p["kind"]) for p in manifests[("glsl330", "toon-shadow:forward")]["passes"]] == [
    ("shadow", "mesh"), ("material", "mesh")], manifests[("glsl330", "toon-shadow:forward")]["passes"]


def edited(target, style, edit):
    doc = copy.deepcopy(manifests[(target, style)])
    edit(doc)
    return doc


def must_fail(label, doc):
    global failures
    if validator.is_valid(doc):
        failures += 1
        print(f"schema accepts what it must refuse: {label}")


def set_key(d, k, v):
    d[k] = v


must_fail("Vulkan keys in an HLSL manifest", edited("hlsl", "toon", lambda m: m["bindings"][0].update({"set": 0, "binding": 0})))
must_fail("HLSL keys in a Vulkan manifest", edited("glsl", "toon", lambda m: m["bindings"][1].update({"register_t": 1})))
must_fail("a GL image without its unit", edited("essl300", "toon", lambda m: m["bindings"][1].pop("unit")))
must_fail("a Godot entry point main", edited("godot", "toon:forward", lambda m: m["passes"][0].update({"entry_point": "main"})))
must_fail("a unit in a Godot manifest", edited("godot", "toon:forward", lambda m: m["bindings"][1].update({"unit": 1})))
must_fail("an MSL image without its sampler", edited("msl", "toon", lambda m: m["bindings"][1].pop("sampler")))
must_fail("binding 64", edited("spirv", "toon", lambda m: m["bindings"][1].update({"binding": 64})))
must_fail("an unknown language", edited("glsl", "toon", lambda m: m["passes"][0].update({"language": "wgsl"})))
must_fail("Metal's entry point main", edited("msl", "toon", lambda m: m["passes"][0].update({"entry_point": "main"})))
must_fail("an HLSL pass without its profile", edited("hlsl", "toon", lambda m: m["passes"][0].pop("profile")))
must_fail("a profile on a GLSL pass", edited("glsl", "toon", lambda m: m["passes"][0].update({"profile": "ps_6_0"})))
must_fail("no passes", edited("glsl", "toon", lambda m: set_key(m, "passes", [])))
must_fail("a missing style", edited("glsl", "toon", lambda m: m.pop("style")))
must_fail("a uniform block of 1 MiB", edited("glsl", "edge-light", lambda m: m["uniforms"].update({"size": 1 << 20})))
must_fail("an unknown resource", edited("glsl", "toon", lambda m: m["passes"][0]["inputs"][0].update({"resource": "gbuffer:albedo"})))
must_fail("a mesh pass without its raster state", edited("glsl", "edge-light:forward", lambda m: m["passes"][0].pop("raster")))
must_fail("back faces culled with depth test greater",
          edited("glsl", "translucent:forward", lambda m: m["passes"][-1]["raster"].update({"cull": "back", "depth_test": "greater"})))
must_fail("a full-screen material", edited("glsl", "toon:forward", lambda m: m["passes"][-1].update({"kind": "fullscreen"})))
must_fail("an unknown varying", edited("glsl", "toon:forward", lambda m: m["passes"][-1]["varyings"][0].update({"name": "uv"})))
must_fail("an unknown mode", edited("glsl", "toon", lambda m: m.update({"mode": "tiled"})))
must_fail("an extend of 0", edited("glsl", "glow", lambda m: m.update({"extend": 0})))
must_fail("an unknown distance pass", edited("glsl", "ink-outline", lambda m: m["passes"][0].update({"name": "contour_step1"})))
must_fail("a shadow pass without its size", edited("glsl", "toon-shadow", lambda m: m["passes"][0].pop("size")))
must_fail("a shadow pass at full resolution", edited("glsl", "toon-shadow", lambda m: m["passes"][0].update({"resolution": "full"})))
must_fail("a shadow map of 16384 texels", edited("glsl", "toon-shadow", lambda m: m["passes"][0].update({"size": [16384, 16384]})))
must_fail("a shadow matrix as a vec4", edited("glsl", "toon-shadow", lambda m: m["uniforms"]["members"][1].update({"type": "vec4"})))
sys.exit(1 if failures else 0)
