"""What the add-on refuses, each with its message and nothing drawn: a mesh-curvature style on a
mesh without `_MEAN_CURVATURE` (drawn as stylrun draws it with the attribute), a tangent style on
a mesh without UVs (drawn with one), a missing style file, a mesh over the corner limit, and
manifests the contract says a reader must refuse (docs/manifest.md).

blender -b --factory-startup --python refusals.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR
"""
import json
import os
import shutil
import sys

import bpy  # noqa: F401

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out, rest, addon, checks = scene.start()
toon = os.path.join(source, "styles", "toon.yaml")
setup = scene.setup_styled


def variant(name, base, extra):
    return scene.variant(source, out, name, base, extra)


# A style that reads the mesh's mean curvature, on a mesh without it: refused, nothing drawn.
needs_curvature = variant("mesh-curvature", "edge-light", "\nquality:\n  curvature_estimator: mesh\n")
folder = os.path.join(out, "mesh-curvature")
os.makedirs(folder, exist_ok=True)
reference = scene.read_png(scene.stylrun(stylrun, needs_curvature, mesh, folder))
obj = setup(needs_curvature, folder, curvature=False)
refused = scene.render(os.path.join(folder, "refused.png"))
status = addon.frame.OBJECT_STATUS.get(obj.name) or ""
checks.expect(
    status.startswith("refused:") and "_MEAN_CURVATURE" in status and "curvature_estimator" in status,
    "a mesh without _MEAN_CURVATURE is refused for a mesh-curvature style (%s)" % status,
)
checks.expect(not any(refused[1][3::4]), "the refused object is not drawn")
# The same style on the mesh with the attribute (stylrun's own) is drawn as stylrun draws it.
obj = setup(needs_curvature, folder, curvature=True)
checks.expect(
    scene.matches("mesh curvature", reference, scene.render(os.path.join(folder, "drawn.png"))),
    "with the attribute the mesh-curvature style matches stylrun",
)

# A missing style file, and a mesh over the corner limit (lowered here): each a message, not drawn.
folder = os.path.join(out, "mesh-curvature")
missing = os.path.join(out, "no-such-style.yaml")
obj = setup(missing, folder)
image = scene.render(os.path.join(folder, "missing.png"))
status = addon.frame.OBJECT_STATUS.get(obj.name) or ""
checks.expect(
    "no such style file" in status and "no-such-style.yaml" in status and not any(image[1][3::4]),
    "a missing style file is named and nothing is drawn (%s)" % status,
)
limit = addon.mesh.MAX_CORNERS
addon.mesh.MAX_CORNERS = 100
obj = setup(toon, folder)
image = scene.render(os.path.join(folder, "too-big.png"))
addon.mesh.MAX_CORNERS = limit
status = addon.frame.OBJECT_STATUS.get(obj.name) or ""
checks.expect(
    status.startswith("refused:")
    and "triangle corners, over the add-on's 100" in status
    and not any(image[1][3::4]),
    "a mesh over the corner limit is refused (%s)" % status,
)

# Tangents (brushed-metal's LIC along the tangent field) need a UV map: refused without one,
# drawn with one (Blender's MikkTSpace tangents are not stylrun's, so no comparison here).
brushed = os.path.join(source, "styles", "brushed-metal.yaml")
obj = setup(brushed, folder)
image = scene.render(os.path.join(folder, "no-uv.png"))
status = addon.frame.OBJECT_STATUS.get(obj.name) or ""
checks.expect(
    status.startswith("refused:") and "UV map" in status and not any(image[1][3::4]),
    "a tangent style on a mesh without UVs is refused (%s)" % status,
)
obj.data.uv_layers.new(name="UVMap")
image = scene.render(os.path.join(folder, "uv.png"))
checks.expect(
    addon.frame.OBJECT_STATUS.get(obj.name, "absent") is None and any(image[1][3::4]),
    "with a UV map it is drawn",
)

# What the manifest contract says a reader must refuse (docs/manifest.md), on toon's manifest.
good = addon.compile.STATES[os.path.abspath(toon)].good
for what, edit, expected in (
    ("an unknown resolution", lambda m: m["passes"][0].update(resolution="quarter"), "resolution 'quarter'"),
    ("a mesh pass", lambda m: m["passes"][0].update(kind="mesh"), "of kind 'mesh'"),
    ("forward mode", lambda m: m.update(mode="forward"), "mode 'forward'"),
    ("an unknown G-buffer channel", lambda m: m["gbuffer"].append("albedo"), "channel 'albedo'"),
):
    folder = os.path.join(out, "manifest")
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(good.folder, folder)
    manifest = json.loads(json.dumps(good.manifest))
    edit(manifest)
    with open(os.path.join(folder, "style.json"), "w", encoding="utf-8") as f:
        json.dump(manifest, f)
    try:
        addon.manifest.load(os.path.join(folder, "style.json"))
        message = "accepted"
    except addon.manifest.Refusal as e:
        message = str(e)
    checks.expect(expected in message, "%s is refused (%s)" % (what, message))

checks.exit()
