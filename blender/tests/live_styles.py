"""In one Blender process, what happens when files change: a style edited on disk and rendered
again shows the change; a broken style shows its located diagnostic and the last good image
stays; a changed image the style reads compiles it again; a style saved while stylc compiles it
is compiled again; an animation render draws each frame.

blender -b --factory-startup --python live_styles.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR
"""
import os
import shutil
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out, rest, addon, checks = scene.start()
toon = os.path.join(source, "styles", "toon.yaml")
setup = scene.setup_styled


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

checks.exit()
