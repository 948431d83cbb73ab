"""The packaged zip installs and enables as a user's add-on: the engine, the material property and
the preference that finds stylc.

blender -b --factory-startup --python install_zip.py -- ZIP STYLC
"""
import os
import sys

import addon_utils
import bpy

zip_path, stylc = sys.argv[sys.argv.index("--") + 1 :]
failed = 0


def expect(ok, message):
    global failed
    print(("ok: " if ok else "FAILED: ") + message, flush=True)
    failed += not ok


bpy.ops.preferences.addon_install(filepath=zip_path)
addon_utils.enable("stylc_render", default_set=True, handle_error=None)
expect("stylc_render" in bpy.context.preferences.addons, "the add-on is enabled")
expect(
    "STYLC" in {e.bl_idname for e in bpy.types.RenderEngine.__subclasses__()},
    "the engine 'stylc' is registered",
)
expect(hasattr(bpy.types.Material, "stylc"), "materials have the style property")
prefs = bpy.context.preferences.addons["stylc_render"].preferences
prefs.stylc_path = stylc
import stylc_render.compile  # noqa: E402  (the installed copy)

expect(
    stylc_render.compile.find_stylc(prefs.stylc_path) == os.path.abspath(stylc), "the preference names stylc"
)
expect(stylc_render.compile.__file__.startswith(os.environ["HOME"]), "the installed copy is the one loaded")
addon_utils.disable("stylc_render")
expect(not hasattr(bpy.types.Material, "stylc"), "disabling removes the property")
print("%d failed" % failed)
sys.exit(1 if failed else 0)
