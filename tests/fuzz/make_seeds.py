#!/usr/bin/env python3
"""Seed inputs for the loader fuzz targets (scripts/fuzz.sh runs this): small glTF files with
embedded buffers that use each feature the loader handles (indexed and not, strips and fans,
sparse accessors, morph targets, double-sided materials, lines, node hierarchies, quantized
attributes, .glb), suzanne from the shared meshes embedded whole, and small OBJ files.
Usage: make_seeds.py gltf|obj OUT_DIR [SHARED_MESH_DIR]"""
import base64, json, os, struct, sys


def gltf(buffer, body):
    doc = {"asset": {"version": "2.0"},
           "buffers": [{"byteLength": len(buffer),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}]}
    doc.update(body)
    return json.dumps(doc).encode()


def glb(buffer, body):
    doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(buffer)}]}
    doc.update(body)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    buffer += b"\0" * (-len(buffer) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(buffer), b"BIN\0") + buffer
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


QUAD = struct.pack("<12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
IDX = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
VIEWS = [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}]
POS = {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]}
IND = {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}


def scene(meshes, accessors, views=VIEWS, nodes=None, **extra):
    body = {"scenes": [{"nodes": [0]}], "nodes": nodes or [{"mesh": 0}], "meshes": meshes,
            "bufferViews": views, "accessors": accessors}
    body.update(extra)
    return body


def gltf_seeds(out, shared):
    s = {}
    s["indexed.gltf"] = gltf(QUAD + IDX, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], [POS, IND]))
    s["fan.gltf"] = gltf(QUAD, scene([{"primitives": [{"attributes": {"POSITION": 0}, "mode": 6}]}], [POS], VIEWS[:1]))
    s["strip.gltf"] = gltf(QUAD, scene([{"primitives": [{"attributes": {"POSITION": 0}, "mode": 5}]}], [POS], VIEWS[:1]))
    s["lines.gltf"] = gltf(QUAD + IDX, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1},
                                                           {"attributes": {"POSITION": 0}, "mode": 1}]}], [POS, IND]))
    s["double-sided.gltf"] = gltf(QUAD + IDX, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
                                                  [POS, IND], materials=[{"doubleSided": True}]))
    sparse_bin = QUAD + IDX + struct.pack("<H2x3f", 2, 0, 3, 0)
    sparse = dict(POS, sparse={"count": 1, "indices": {"bufferView": 2, "componentType": 5123}, "values": {"bufferView": 3}})
    s["sparse.gltf"] = gltf(sparse_bin, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], [sparse, IND],
                                             VIEWS + [{"buffer": 0, "byteOffset": 60, "byteLength": 2},
                                                      {"buffer": 0, "byteOffset": 64, "byteLength": 12}]))
    morph_bin = QUAD + IDX + struct.pack("<12f", 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0)
    s["morph.gltf"] = gltf(morph_bin, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "targets": [{"POSITION": 2}]}],
                                             "weights": [0.5]}],
                                           [POS, IND, {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC3"}],
                                           VIEWS + [{"buffer": 0, "byteOffset": 60, "byteLength": 48}]))
    s["hierarchy.gltf"] = gltf(QUAD + IDX, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], [POS, IND],
                                                nodes=[{"children": [1], "rotation": [0, 0, 0.7071068, 0.7071068]},
                                                       {"children": [2], "scale": [-1, 2, 1]},
                                                       {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1]}]))
    quant = struct.pack("<12b", -127, -127, 0, 127, -127, 0, 127, 127, 0, -127, 127, 0)
    s["quantized.gltf"] = gltf(quant + IDX, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
                                                 [{"bufferView": 0, "componentType": 5120, "normalized": True, "count": 4, "type": "VEC3"}, IND],
                                                 [{"buffer": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 12}],
                                                 extensionsUsed=["KHR_mesh_quantization"], extensionsRequired=["KHR_mesh_quantization"]))
    s["binary.glb"] = glb(QUAD + IDX, scene([{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], [POS, IND]))
    if shared and os.path.exists(os.path.join(shared, "suzanne.gltf")):
        doc = json.load(open(os.path.join(shared, "suzanne.gltf")))
        data = open(os.path.join(shared, doc["buffers"][0]["uri"]), "rb").read()
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
        s["suzanne.gltf"] = json.dumps(doc).encode()
    for name, data in s.items():
        open(os.path.join(out, name), "wb").write(data)


def obj_seeds(out):
    s = {
        "quad.obj": "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n",
        "negative.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n",
        "normals-only.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n",
        "cube.obj": "".join("v %d %d %d\n" % (x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)) +
                    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n",
        "groups.obj": "# comment\no thing\ng part\ns 1\nusemtl red\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\nl 1 2\np 1\n",
    }
    for name, text in s.items():
        open(os.path.join(out, name), "w").write(text)


if __name__ == "__main__":
    kind, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    if kind == "gltf":
        gltf_seeds(out, sys.argv[3] if len(sys.argv) > 3 else None)
    else:
        obj_seeds(out)
