"""What the Blender tests share: the add-on loaded from the source tree, stylrun's exported mesh and
view as a Blender object and camera, an F12 render to PNG, and clients_test.cpp's comparison."""
import array
import json
import math
import os
import struct
import subprocess
import sys

import bpy
from mathutils import Matrix

SIZE = 256


def load_addon(source_dir):
    sys.path.insert(0, os.path.join(source_dir, "blender"))
    import stylc_render

    stylc_render.register()
    return stylc_render


def _accessor(gltf, blob, index):
    a = gltf["accessors"][index]
    view = gltf["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    kind = {5126: "f", 5125: "I"}[a["componentType"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    values = array.array(kind)
    values.frombytes(blob[start : start + a["count"] * width * 4])
    return values, width


def import_mesh(path, name="styled", curvature=True):
    """stylrun's exported glTF as a Blender object: glTF's Y up turned into Blender's Z up, its
    normals as custom split normals and its mean curvature as the `_MEAN_CURVATURE` attribute."""
    with open(path, encoding="utf-8") as f:
        gltf = json.load(f)
    uri = gltf["buffers"][0]["uri"]
    if uri.startswith("data:"):
        import base64

        blob = base64.b64decode(uri.split(",", 1)[1])
    else:
        with open(os.path.join(os.path.dirname(path), uri), "rb") as f:
            blob = f.read()
    prim = gltf["meshes"][0]["primitives"][0]
    pos, _ = _accessor(gltf, blob, prim["attributes"]["POSITION"])
    nor, _ = _accessor(gltf, blob, prim["attributes"]["NORMAL"])
    idx, _ = _accessor(gltf, blob, prim["indices"])
    z_up = lambda v, i: (v[i], -v[i + 2], v[i + 1])
    verts = [z_up(pos, i) for i in range(0, len(pos), 3)]
    faces = [tuple(idx[i : i + 3]) for i in range(0, len(idx), 3)]
    me = bpy.data.meshes.new(name)
    me.from_pydata(verts, [], faces)
    me.polygons.foreach_set("use_smooth", [True] * len(faces))
    me.use_auto_smooth = True
    me.normals_split_custom_set_from_vertices([z_up(nor, i) for i in range(0, len(nor), 3)])
    if curvature and "_MEAN_CURVATURE" in prim["attributes"]:
        k, _ = _accessor(gltf, blob, prim["attributes"]["_MEAN_CURVATURE"])
        me.attributes.new("_MEAN_CURVATURE", "FLOAT", "POINT").data.foreach_set("value", k)
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def set_camera(view_json):
    """The scene camera at stylrun's view: its Y-up view matrix and Vulkan projection in Blender."""
    with open(view_json, encoding="utf-8") as f:
        v = json.load(f)
    view = Matrix(v["view_matrix"])
    p = v["projection_matrix"]
    near = p[2][3] / p[2][2]
    far = p[2][2] * near / (p[2][2] + 1.0)
    cam_data = bpy.data.cameras.new("stylrun")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.angle_y = 2.0 * math.atan(1.0 / abs(p[1][1]))
    cam_data.clip_start, cam_data.clip_end = near, far
    cam = bpy.data.objects.new("stylrun", cam_data)
    bpy.context.scene.collection.objects.link(cam)
    z_up = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))
    cam.matrix_world = z_up @ view.inverted()
    bpy.context.scene.camera = cam
    return cam


def setup_scene(size=(SIZE, SIZE)):
    for collection in (
        bpy.data.objects,
        bpy.data.meshes,
        bpy.data.cameras,
        bpy.data.lights,
        bpy.data.materials,
    ):
        for item in list(collection):
            collection.remove(item)
    scene = bpy.context.scene
    scene.render.engine = "STYLC"
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True
    scene.render.dither_intensity = 0.0  # Blender dithers 8-bit outputs by default
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.image_settings.color_depth = "8"
    return scene


def setup_styled(style_path, folder, curvature=True):
    """An empty scene with stylrun's exported mesh in `folder`, its material naming the style, and
    stylrun's camera; the view transform Raw (docs/blender.md, "Colour management")."""
    setup_scene()
    bpy.context.scene.view_settings.view_transform = "Raw"
    obj = import_mesh(os.path.join(folder, "mesh.gltf"), curvature=curvature)
    style_material(obj, style_path)
    set_camera(os.path.join(folder, "view.json"))
    return obj


def variant(source, out, name, base, extra):
    """out/NAME.yaml: styles/BASE.yaml with `extra` appended (a quality section)."""
    path = os.path.join(out, name + ".yaml")
    with open(os.path.join(source, "styles", base + ".yaml"), encoding="utf-8") as f:
        text = f.read()
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + extra)
    return path


def style_material(obj, style_path):
    mat = bpy.data.materials.new(os.path.basename(style_path))
    mat.stylc.style_path = style_path
    obj.data.materials.clear()
    obj.data.materials.append(mat)
    return mat


def render(path):
    bpy.context.scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    return read_png(path)


def read_png(path):
    image = bpy.data.images.load(path, check_existing=False)
    image.colorspace_settings.name = "Non-Color"
    pixels = array.array("f", bytes(4 * 4 * image.size[0] * image.size[1]))
    image.pixels.foreach_get(pixels)
    size = tuple(image.size)
    bpy.data.images.remove(image)
    return size, pixels


def stylrun(binary, style, mesh, out_dir, extra=(), size=(SIZE, SIZE)):
    """stylrun's image of the style, and its mesh and view for Blender to draw the same."""
    png = os.path.join(out_dir, "stylrun.png")
    command = [
        binary,
        style,
        "--mesh",
        mesh,
        "--size",
        "%dx%d" % size,
        "--export-mesh",
        os.path.join(out_dir, "mesh.gltf"),
        "--export-view",
        os.path.join(out_dir, "view.json"),
        "-o",
        png,
        *extra,
    ]
    run = subprocess.run(command, capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        raise RuntimeError("stylrun failed: %s\n%s" % (" ".join(command), run.stderr))
    return png


def compare(a, b, bound=2.0 / 255.0 + 1e-6):
    """clients_test.cpp's measure: (covered in both, within bound, covered in one only, worst)."""
    (size_a, pa), (size_b, pb) = a, b
    if size_a != size_b:
        raise RuntimeError("image sizes differ: %s and %s" % (size_a, size_b))
    both = within = one = 0
    worst = 0.0
    for i in range(0, len(pa), 4):
        ca, cb = pa[i + 3] > 0, pb[i + 3] > 0
        if ca != cb:
            one += 1
        if not (ca and cb):
            continue
        both += 1
        e = max(abs(pa[i + k] - pb[i + k]) for k in range(4))
        within += e <= bound
        worst = max(worst, e)
    return both, within, one, worst


def measure(what, reference, image):
    """compare(), printed; (covered in both, share within 2/255, covered in one only)."""
    both, within, one, worst = compare(reference, image)
    share = within / both if both else 0.0
    print(
        "%s: %d pixels covered in both, %.3f %% within 2/255, %d covered in one only; worst %.1f/255"
        % (what, both, 100 * share, one, worst * 255),
        flush=True,
    )
    return both, share, one


def matches(what, reference, image):
    """The clients' bound: 2/255 on 99 % of the pixels covered in both, coverage equal but at
    silhouettes, and the object covering a twentieth of the image."""
    both, share, one = measure(what, reference, image)
    (w, h), _ = image
    return both > w * h // 20 and share >= 0.99 and one <= both // 50


def start():
    """A test script's arguments (after --: SOURCE_DIR STYLC STYLRUN MESH OUT_DIR [MORE...]), the
    add-on loaded from the source tree with $STYLC set, and its Checks."""
    source, stylc, stylrun, mesh, out, *more = sys.argv[sys.argv.index("--") + 1 :]
    os.environ["STYLC"] = stylc
    os.makedirs(out, exist_ok=True)
    return source, stylc, stylrun, mesh, out, more, load_addon(source), Checks()


class Checks:
    """Counts failed expectations; the script exits 1 if there is one."""

    def __init__(self):
        self.failed = 0

    def expect(self, ok, message):
        print(("ok: " if ok else "FAILED: ") + message, flush=True)
        self.failed += not ok

    def exit(self):
        print("%d failed" % self.failed, flush=True)
        sys.exit(1 if self.failed else 0)
