"""F12 renders of example styles in Blender against stylrun on the same mesh and camera:
2/255 on 99 % of the pixels covered in both (the clients' bound, examples/clients_test.cpp).

blender -b --factory-startup --python compare_styles.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR STYLE...
(STYLE@WxH at another size than 256x256: the aspect ratio reaches the `view` uniform)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out, styles, addon, checks = scene.start()
for name in styles:
    style, _, size = name.partition("@")
    size = tuple(int(v) for v in size.split("x")) if size else (scene.SIZE, scene.SIZE)
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(source, "styles", style + ".yaml")
    reference = scene.read_png(scene.stylrun(stylrun, path, mesh, folder, size=size))
    scene.setup_scene(size)
    bpy_scene = __import__("bpy").context.scene
    bpy_scene.view_settings.view_transform = "Raw"
    obj = scene.import_mesh(os.path.join(folder, "mesh.gltf"))
    scene.style_material(obj, path)
    scene.set_camera(os.path.join(folder, "view.json"))
    image = scene.render(os.path.join(folder, "blender.png"))
    status = addon.frame.OBJECT_STATUS.get(obj.name, "absent from the frame")
    checks.expect(status is None, "%s: the object is drawn (%s)" % (name, status))
    both, share, one = scene.measure(name, reference, image)
    checks.expect(both > size[0] * size[1] // 20, "%s: the object covers the image" % name)
    checks.expect(share >= 0.99, "%s: 99 %% of the covered pixels within 2/255" % name)
    checks.expect(one <= both // 50, "%s: the coverage is stylrun's but at silhouettes" % name)
checks.exit()
