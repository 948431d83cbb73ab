#!/usr/bin/env python3
"""Writes box-on-floor.gltf: a 4x4 floor (material "Floor"), a unit box standing on it (material
"Box") and a directional light "sun" (KHR_lights_punctual), with its buffer embedded. Run again
only to change the scene; the file it writes is committed."""
import base64, json, math, struct

def winding_fixed(verts, tris, outward):
    out = []
    for a, b, c in tris:
        u = [verts[b][i] - verts[a][i] for i in range(3)]
        v = [verts[c][i] - verts[a][i] for i in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        centre = [(verts[a][i] + verts[b][i] + verts[c][i]) / 3 for i in range(3)]
        o = outward(centre)
        out.append((a, b, c) if sum(n[i] * o[i] for i in range(3)) > 0 else (a, c, b))
    return out

floor_v = [(-2, 0, -2), (2, 0, -2), (2, 0, 2), (-2, 0, 2)]
floor_t = winding_fixed(floor_v, [(0, 1, 2), (0, 2, 3)], lambda c: (0, 1, 0))
box_v = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
box_t = winding_fixed(box_v, [t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))], lambda c: c)

blob, views, accessors = b"", [], []
def add(verts, tris):
    global blob
    pos = b"".join(struct.pack("<3f", *v) for v in verts)
    idx = b"".join(struct.pack("<3H", *t) for t in tris)
    for data, target in ((pos, 34962), (idx, 34963)):
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
        blob += data + b"\0" * (-len(data) % 4)
    lo = [min(v[i] for v in verts) for i in range(3)]
    hi = [max(v[i] for v in verts) for i in range(3)]
    accessors.append({"bufferView": len(views) - 2, "componentType": 5126, "count": len(verts), "type": "VEC3", "min": lo, "max": hi})
    accessors.append({"bufferView": len(views) - 1, "componentType": 5123, "count": 3 * len(tris), "type": "SCALAR"})
    return {"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1}

floor, box = add(floor_v, floor_t), add(box_v, box_t)
floor["material"], box["material"] = 0, 1
# The sun's node turns its +Z (toward the light) to azimuth 60, elevation 45.
az, el = math.radians(60), math.radians(45)
d = (math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az))
axis = (-d[1], d[0], 0.0)  # cross((0, 0, 1), d)
s = math.sqrt(sum(a * a for a in axis))
half = math.acos(d[2]) / 2
rotation = [axis[0] / s * math.sin(half), axis[1] / s * math.sin(half), 0.0, math.cos(half)]
gltf = {
    "asset": {"version": "2.0", "generator": "examples/scenes/make_box_on_floor.py"},
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [{"name": "sun", "type": "directional", "intensity": 1}]}},
    "scene": 0,
    "scenes": [{"nodes": [0, 1, 2]}],
    "nodes": [{"name": "floor", "mesh": 0}, {"name": "box", "mesh": 1, "translation": [0, 0.5, 0]},
              {"name": "sun", "rotation": rotation, "extensions": {"KHR_lights_punctual": {"light": 0}}}],
    "meshes": [{"name": "Floor", "primitives": [floor]}, {"name": "Box", "primitives": [box]}],
    "materials": [{"name": "Floor"}, {"name": "Box"}],
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
    "bufferViews": views,
    "accessors": accessors,
}
with open("box-on-floor.gltf", "w") as f:
    json.dump(gltf, f, indent=1)
    f.write("\n")
