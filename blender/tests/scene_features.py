"""Scene features against a reference: a sun lamp named like the style's light (stylrun
--light), the shadow it casts (toon-shadow's shadow map drawn from the lamp), two styled objects composited by depth and an unstyled one listed, the views operator,
half-resolution passes against stylrun, and the colour-management warning.

blender -b --factory-startup --python scene_features.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR
"""
import math
import os
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out, rest, addon, checks = scene.start()
toon = os.path.join(source, "styles", "toon.yaml")
setup = scene.setup_styled


def variant(name, base, extra):
    return scene.variant(source, out, name, base, extra)



def sun_lamp(name, azimuth, elevation):
    """A sun lamp toward style-space (azimuth, elevation) in degrees, as stylrun's --light."""
    az, el = math.radians(azimuth), math.radians(elevation)
    toward_style = Vector((math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az)))
    toward = addon.lights.BLENDER_FROM_STYLE @ toward_style
    sun = bpy.data.objects.new(name, bpy.data.lights.new(name, "SUN"))
    sun.rotation_euler = toward.to_track_quat("Z", "Y").to_euler()
    bpy.context.scene.collection.objects.link(sun)


# A sun lamp named after the style's light replaces it: stylrun with --light key=AZ,EL.
folder = os.path.join(out, "sun")
os.makedirs(folder, exist_ok=True)
reference = scene.read_png(scene.stylrun(stylrun, toon, mesh, folder, ["--light", "key=-60,10"]))
obj = setup(toon, folder)
sun_lamp("key", -60, 10)
checks.expect(
    scene.matches("sun lamp 'key'", reference, scene.render(os.path.join(folder, "blender.png"))),
    "a sun lamp named 'key' lights the style as stylrun's --light key=-60,10",
)

# Its cast shadows: toon-shadow's shadow map drawn from the lamp, from the side, where Suzanne's
# brows and ears shadow her face (as docs/images/shadows.png).
folder = os.path.join(out, "shadow")
os.makedirs(folder, exist_ok=True)
toon_shadow = os.path.join(source, "styles", "toon-shadow.yaml")
reference = scene.read_png(scene.stylrun(stylrun, toon_shadow, mesh, folder, ["--light", "key=100,20"]))
unshadowed = scene.read_png(scene.stylrun(stylrun, toon, mesh, os.path.join(out, "sun"), ["--light", "key=100,20"]))
obj = setup(toon_shadow, folder)
sun_lamp("key", 100, 20)
image = scene.render(os.path.join(folder, "blender.png"))
status = addon.frame.OBJECT_STATUS.get(obj.name, "absent from the frame")
checks.expect(status is None, "toon-shadow is drawn (%s)" % status)
checks.expect(
    scene.matches("toon-shadow, sun lamp 'key'", reference, image),
    "the lamp's cast shadows are stylrun's (--light key=100,20)",
)
checks.expect(
    not scene.matches("toon without shadows", unshadowed, image), "and there are shadows to see"
)
folder = os.path.join(out, "sun")

# Two styled objects and one without a style: the nearer object's style wins where they overlap.
gooch = os.path.join(source, "styles", "gooch.yaml")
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

# Half-resolution LIC and distance passes: their blocks pair rows from the top on every target
# (templates/lib/half_rows.glsl), so Blender's OpenGL draws stylrun's image there too.
for name, base, extra in (
    ("woven-half", "woven", "\nquality:\n  lic_resolution: half\n  lic_field: half\n"),
    ("glow-half", "glow", "\nquality:\n  distance_resolution: half\n"),
):
    path = variant(name, base, extra)
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    png = scene.stylrun(stylrun, path, mesh, folder)
    obj = setup(path, folder)
    image = scene.render(os.path.join(folder, "blender.png"))
    checks.expect(scene.matches(name, scene.read_png(png), image), "%s (half-resolution passes) matches stylrun" % name)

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
