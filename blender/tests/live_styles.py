"""In one Blender process: a style edited on disk and rendered again shows the change; a broken
style shows its located diagnostic and the last good image stays; a style the mesh cannot feed is
refused with a message; half-resolution passes and a sun lamp bound by name match stylrun; the
colour-management warning and its fix.

blender -b --factory-startup --python live_styles.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR [STYLGL]
"""
import json
import math
import os
import shutil
import subprocess
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out, *rest = sys.argv[sys.argv.index("--") + 1 :]
stylgl = rest[0] if rest else None
os.environ["STYLC"] = stylc
addon = scene.load_addon(source)
checks = scene.Checks()
os.makedirs(out, exist_ok=True)


def setup(style_path, folder, curvature=True):
    scene.setup_scene()
    bpy.context.scene.view_settings.view_transform = "Raw"
    obj = scene.import_mesh(os.path.join(folder, "mesh.gltf"), curvature=curvature)
    scene.style_material(obj, style_path)
    scene.set_camera(os.path.join(folder, "view.json"))
    return obj


def variant(name, base, extra):
    path = os.path.join(out, name + ".yaml")
    with open(os.path.join(source, "styles", base + ".yaml"), encoding="utf-8") as f:
        text = f.read()
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + extra)
    return path


# Edited on disk, then broken: one style file, one object, three renders.
live = os.path.join(out, "live.yaml")
shutil.copy(os.path.join(source, "styles", "toon.yaml"), live)
folder = os.path.join(out, "live")
os.makedirs(folder, exist_ok=True)
first_ref = scene.read_png(scene.stylrun(stylrun, live, mesh, folder))
obj = setup(live, folder)
first = scene.render(os.path.join(folder, "first.png"))
checks.expect(scene.matches("live.yaml", first_ref, first), "the style as copied matches stylrun")
with open(live, encoding="utf-8") as f:
    text = f.read()
checks.expect("#4a3658" in text, "toon.yaml has the shadow tone the test edits")
with open(live, "w", encoding="utf-8") as f:
    f.write(text.replace("#4a3658", "#1f7a3a"))
edited_ref = scene.read_png(scene.stylrun(stylrun, live, mesh, folder))
edited = scene.render(os.path.join(folder, "edited.png"))
checks.expect(edited[1] != first[1], "the render after the edit differs from the first")
checks.expect(
    scene.matches("live.yaml edited", edited_ref, edited), "the edited style matches stylrun's edited image"
)
state = addon.compile.STATES[os.path.abspath(live)]
checks.expect(state.compiles == 2, "two compiles, one per version of the file (%d)" % state.compiles)
broken_text = text.replace("#4a3658", "#1f7a3a").replace("behavior: diffuse(key)", "behavior: diffuse(kye)")
checks.expect(broken_text != text.replace("#4a3658", "#1f7a3a"), "the test breaks the style's behavior")
with open(live, "w", encoding="utf-8") as f:
    f.write(broken_text)
broken_line = next(i + 1 for i, line in enumerate(broken_text.splitlines()) if "diffuse(kye)" in line)
broken = scene.render(os.path.join(folder, "broken.png"))
checks.expect(broken[1] == edited[1], "a broken style keeps the last good image")
print("diagnostic:", state.diagnostic, flush=True)
checks.expect(
    state.location is not None
    and state.location[0].endswith("live.yaml")
    and state.location[1] == broken_line,
    "the diagnostic is located at live.yaml:%d (%s)" % (broken_line, state.location),
)
checks.expect(
    state.diagnostic is not None
    and "live.yaml:%d:" % broken_line in state.diagnostic
    and "kye" in state.diagnostic,
    "the diagnostic names the file, the line and the unknown light",
)
checks.expect(state.good is not None, "the last good compile is kept")
checks.expect(
    addon.engine.diagnostics() == [(os.path.abspath(live), state.diagnostic)], "the engine reports it"
)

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

# Half-resolution LIC and distance passes, against the OpenGL client (stylgl): on glsl330 both
# differ from stylrun there (docs/blender.md, "Known differences"), and agree with each other.
for name, base, extra in (
    ("woven-half", "woven", "\nquality:\n  lic_resolution: half\n  lic_field: half\n"),
    ("glow-half", "glow", "\nquality:\n  distance_resolution: half\n"),
):
    if not stylgl:
        print("skipped: %s (no stylgl, the OpenGL client, to compare with)" % name)
        continue
    path = variant(name, base, extra)
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    scene.stylrun(stylrun, path, mesh, folder)
    compiled = subprocess.run(
        [stylc, path, "--target", "glsl330", "-o", os.path.join(folder, "gl.frag")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    checks.expect(compiled.returncode == 0, "%s compiles for the OpenGL client: %s" % (name, compiled.stderr))
    gl_png = os.path.join(folder, "opengl.png")
    drawn = subprocess.run(
        [
            stylgl,
            "--manifest",
            os.path.join(folder, "gl.json"),
            "--mesh",
            os.path.join(folder, "mesh.gltf"),
            "--view",
            os.path.join(folder, "view.json"),
            "--size",
            "%dx%d" % (scene.SIZE, scene.SIZE),
            "-o",
            gl_png,
        ],
        capture_output=True,
        text=True,
        timeout=60,
        env=dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", EGL_PLATFORM="surfaceless"),
    )
    checks.expect(drawn.returncode == 0, "stylgl draws %s: %s" % (name, drawn.stderr))
    obj = setup(path, folder)
    image = scene.render(os.path.join(folder, "blender.png"))
    checks.expect(
        drawn.returncode == 0 and scene.matches(name, scene.read_png(gl_png), image),
        "%s (half-resolution passes) matches the OpenGL client" % name,
    )

# A sun lamp named after the style's light replaces it: stylrun with --light key=AZ,EL.
folder = os.path.join(out, "sun")
os.makedirs(folder, exist_ok=True)
toon = os.path.join(source, "styles", "toon.yaml")
reference = scene.read_png(scene.stylrun(stylrun, toon, mesh, folder, ["--light", "key=-60,10"]))
obj = setup(toon, folder)
az, el = math.radians(-60), math.radians(10)
toward_style = Vector((math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az)))
toward = addon.lights.BLENDER_FROM_STYLE @ toward_style
sun = bpy.data.objects.new("key", bpy.data.lights.new("key", "SUN"))
sun.rotation_euler = toward.to_track_quat("Z", "Y").to_euler()
bpy.context.scene.collection.objects.link(sun)
checks.expect(
    scene.matches("sun lamp 'key'", reference, scene.render(os.path.join(folder, "blender.png"))),
    "a sun lamp named 'key' lights the style as stylrun's --light key=-60,10",
)

# An image the style reads (a colour map's ramp) changed on disk: compiled again, drawn anew.
folder = os.path.join(out, "image dir")  # a space: the depfile escapes it
os.makedirs(os.path.join(folder, "styles"), exist_ok=True)
os.makedirs(os.path.join(folder, "ramps"), exist_ok=True)
skin = os.path.join(folder, "styles", "skin.yaml")
shutil.copy(os.path.join(source, "examples", "cmake", "styles", "skin.yaml"), skin)
ramp = os.path.join(folder, "ramps", "skin.png")
shutil.copy(os.path.join(source, "examples", "cmake", "ramps", "skin.png"), ramp)
scene.stylrun(stylrun, skin, mesh, folder)
obj = setup(skin, folder)
before = scene.render(os.path.join(folder, "before.png"))
import png  # noqa: E402  (pypng, which the add-on reads atlases with)

w, h, rows, info = png.Reader(filename=ramp).asRGBA8()
rows = [list(r) for r in rows]
with open(ramp, "wb") as f:  # the ramp reversed, left to right
    png.Writer(w, h, greyscale=False, alpha=True).write(
        f, [sum((r[4 * (w - 1 - x) : 4 * (w - x)] for x in range(w)), []) for r in rows]
    )
reference = scene.read_png(scene.stylrun(stylrun, skin, mesh, folder))
after = scene.render(os.path.join(folder, "after.png"))
checks.expect(
    addon.compile.STATES[os.path.abspath(skin)].compiles == 2, "the changed ramp compiled the style again"
)
checks.expect(
    after[1] != before[1] and scene.matches("skin.yaml, ramp reversed", reference, after),
    "the render after the ramp changed matches stylrun's",
)

# Two styled objects and one without a style: the nearer object's style wins where they overlap.
folder = os.path.join(out, "live")
toon, gooch = (os.path.join(source, "styles", n + ".yaml") for n in ("toon", "gooch"))
images = {}
for case in ("far", "near", "both"):
    setup(toon, folder)
    far = bpy.data.objects["styled"]
    near = scene.import_mesh(os.path.join(folder, "mesh.gltf"), name="near")
    scene.style_material(near, gooch)
    cam = bpy.context.scene.camera
    towards = (cam.matrix_world.translation - far.matrix_world.translation).normalized()
    near.location = towards * 3.5 + cam.matrix_world.to_3x3() @ Vector((0.6, 0, 0))
    plain = scene.import_mesh(os.path.join(folder, "mesh.gltf"), name="plain")
    plain.location = cam.matrix_world.to_3x3() @ Vector((-0.8, 0.3, 0))
    if case == "far":
        bpy.data.objects.remove(near)
    if case == "near":
        bpy.data.objects.remove(far)
    images[case] = scene.render(os.path.join(folder, case + ".png"))[1]
checks.expect(
    addon.frame.OBJECT_STATUS.get("plain", "").startswith("no style"), "an object without a style is listed"
)
both, near_px, far_px = images["both"], images["near"], images["far"]
overlap = sum(1 for i in range(3, len(both), 4) if near_px[i] > 0 and far_px[i] > 0)
checks.expect(overlap > 500, "the two objects overlap on screen (%d pixels)" % overlap)
wrong = sum(
    1
    for i in range(0, len(both), 4)
    if both[i : i + 4] != (near_px[i : i + 4] if near_px[i + 3] > 0 else far_px[i : i + 4])
)
checks.expect(
    wrong == 0, "each pixel is the nearer object's, and nothing of the unstyled one (%d differ)" % wrong
)

# Parametrization and behavior views: stylrun --debug-views on the active object, as images.
bpy.context.view_layer.objects.active = bpy.data.objects["styled"]  # toon, from the case above
checks.expect(bpy.ops.stylc.debug_views() == {"FINISHED"}, "the views operator runs")
views = addon.views.LAST_VIEWS.get("styled", [])
for view in ("layer_base", "param_diffuse_key", "gbuffer_normal"):
    image = bpy.data.images.get(addon.views.IMAGE_PREFIX + view)
    checks.expect(
        image is not None
        and image.name in views
        and tuple(image.size) == (scene.SIZE, scene.SIZE)
        and image.packed_file is not None,
        "the view '%s' is a packed image of the render's size" % view,
    )
bpy.context.view_layer.objects.active = bpy.data.objects["plain"]
try:
    refused = bpy.ops.stylc.debug_views()
except RuntimeError as e:  # an operator's ERROR report raises in a script
    refused = str(e)
checks.expect("names no style" in str(refused), "no views of an object without a style (%s)" % refused)

# A missing style file, and a mesh over the corner limit (lowered here): each a message, not drawn.
folder = os.path.join(out, "live")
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

# An animation render: a frame per frame, each drawn with that frame's object transform.
obj = setup(toon, os.path.join(out, "live"))
s = bpy.context.scene
s.frame_start, s.frame_end = 1, 2
for frame, angle in ((1, 0.0), (2, 0.6)):
    obj.rotation_euler = (0.0, 0.0, angle)
    obj.keyframe_insert("rotation_euler", frame=frame)
s.render.filepath = os.path.join(out, "animation", "frame_####")
bpy.ops.render.render(animation=True)
frames = [os.path.join(out, "animation", "frame_%04d.png" % f) for f in (1, 2)]
checks.expect(all(os.path.isfile(f) for f in frames), "the animation wrote frames 1 and 2")
if all(os.path.isfile(f) for f in frames):
    first, second = (scene.read_png(f)[1] for f in frames)
    checks.expect(
        first != second and any(first[3::4]) and any(second[3::4]),
        "each frame draws the object as it is then",
    )
s.frame_set(1)

# Tangents (brushed-metal's LIC along the tangent field) need a UV map: refused without one,
# drawn with one (Blender's MikkTSpace tangents are not stylrun's, so no comparison here).
brushed = os.path.join(source, "styles", "brushed-metal.yaml")
obj = setup(brushed, os.path.join(out, "live"))
image = scene.render(os.path.join(out, "live", "no-uv.png"))
status = addon.frame.OBJECT_STATUS.get(obj.name) or ""
checks.expect(
    status.startswith("refused:") and "UV map" in status and not any(image[1][3::4]),
    "a tangent style on a mesh without UVs is refused (%s)" % status,
)
obj.data.uv_layers.new(name="UVMap")
image = scene.render(os.path.join(out, "live", "uv.png"))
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

# A save while stylc runs (a stylc that appends to the style after compiling it): the next draw
# compiles again, as the file on disk is not the one compiled.
racy = os.path.join(out, "racy.yaml")
shutil.copy(toon, racy)
wrapper = os.path.join(out, "stylc-then-save")
with open(wrapper, "w", encoding="utf-8") as f:
    f.write('#!/bin/sh\n"%s" "$@"\nrc=$?\nprintf "\\n# saved while compiling\\n" >> "$1"\nexit $rc\n' % stylc)
os.chmod(wrapper, 0o755)
obj = setup(racy, os.path.join(out, "live"))
os.environ["STYLC"] = wrapper
scene.render(os.path.join(out, "live", "racy-1.png"))
os.environ["STYLC"] = stylc
state = addon.compile.STATES[os.path.abspath(racy)]
with open(racy, encoding="utf-8") as f:
    checks.expect(
        f.read().endswith("# saved while compiling\n"), "the wrapper saved the style after compiling it"
    )
scene.render(os.path.join(out, "live", "racy-2.png"))
checks.expect(
    state.compiles == 2, "the style saved during its compile is compiled again (%d)" % state.compiles
)
scene.render(os.path.join(out, "live", "racy-3.png"))
checks.expect(state.compiles == 2, "and then not again (%d)" % state.compiles)

# Colour management: Filmic changes the colours; the panel's operator sets what stylrun shows.
bpy.context.scene.view_settings.view_transform = "Filmic"
warning = addon.engine.colour_warning(bpy.context.scene)
checks.expect(
    warning is not None and "Filmic" in warning and "Raw" in warning, "Filmic is warned about (%s)" % warning
)
bpy.context.scene.view_settings.view_transform = "Raw"
bpy.context.scene.render.dither_intensity = 1.0  # Blender's default
warning = addon.engine.colour_warning(bpy.context.scene)
checks.expect(warning is not None and "dither 1.00" in warning, "dithering is warned about (%s)" % warning)
bpy.context.scene.view_settings.view_transform = "Filmic"
bpy.ops.stylc.use_raw_view()
checks.expect(
    addon.engine.colour_warning(bpy.context.scene) is None,
    "the operator sets the Raw view transform, no dither",
)
checks.exit()
