# The mesh stylrun --export-mesh writes (one glTF 2.0 file, its buffer a data URI) as a Godot
# ArrayMesh. Godot 3.2 imports glTF only in the editor, so a program that loads meshes at run time
# reads the file itself: POSITION, NORMAL, TANGENT, the indices, and _MEAN_CURVATURE into UV2.x,
# where the shaders of stylc --target godot read it (Godot 3 meshes have no custom attributes).
extends Reference

const FLOAT = 5126
const UNSIGNED_INT = 5125
const UNSIGNED_SHORT = 5123
const COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}

var error = ""

func _fail(message):
	error = message
	return null

func _buffer(doc, index):
	var buffers = doc.get("buffers", [])
	if index < 0 or index >= buffers.size():
		return _fail("no buffer %d" % index)
	var uri = buffers[index].get("uri", "")
	var comma = uri.find(",")
	if not uri.begins_with("data:") or comma < 0 or uri.substr(0, comma).find(";base64") < 0:
		return _fail("buffer %d is not a base64 data URI (use stylrun --export-mesh)" % index)
	return Marshalls.base64_to_raw(uri.substr(comma + 1, uri.length() - comma - 1))

# The accessor's values as one flat array of numbers, checked against its buffer's size.
func _accessor(doc, buffers, index):
	var accessors = doc.get("accessors", [])
	if index < 0 or index >= accessors.size():
		return _fail("no accessor %d" % index)
	var a = accessors[index]
	var view = doc["bufferViews"][int(a["bufferView"])]
	var type = int(a["componentType"])
	var size = 4 if type == FLOAT or type == UNSIGNED_INT else 2
	if type != FLOAT and type != UNSIGNED_INT and type != UNSIGNED_SHORT:
		return _fail("accessor %d: component type %d" % [index, type])
	var count = int(a["count"]) * COMPONENTS[a["type"]]
	var offset = int(view.get("byteOffset", 0)) + int(a.get("byteOffset", 0))
	var stride = int(view.get("byteStride", 0))
	if stride != 0 and stride != size * COMPONENTS[a["type"]]:
		return _fail("accessor %d: interleaved views are not read here" % index)
	var b = int(view["buffer"])
	if not buffers.has(b):
		buffers[b] = _buffer(doc, b)
		if buffers[b] == null:
			return null
	var bytes = buffers[b]
	if offset < 0 or offset + count * size > bytes.size():
		return _fail("accessor %d runs past its buffer" % index)
	var stream = StreamPeerBuffer.new()
	stream.data_array = bytes.subarray(offset, offset + count * size - 1) if count > 0 else PoolByteArray()
	var out = []
	out.resize(count)
	for i in range(count):
		if type == FLOAT:
			out[i] = stream.get_float()
		elif type == UNSIGNED_INT:
			out[i] = stream.get_u32()
		else:
			out[i] = stream.get_u16()
	return out

func load_mesh(path):
	var file = File.new()
	if file.open(path, File.READ) != OK:
		return _fail("cannot open " + path)
	var parsed = JSON.parse(file.get_as_text())
	file.close()
	if parsed.error != OK:
		return _fail("%s:%d: %s" % [path, parsed.error_line, parsed.error_string])
	var doc = parsed.result
	var primitive = doc["meshes"][0]["primitives"][0]
	var attributes = primitive["attributes"]
	var buffers = {}
	var positions = _accessor(doc, buffers, int(attributes["POSITION"]))
	var normals = _accessor(doc, buffers, int(attributes["NORMAL"]))
	var indices = _accessor(doc, buffers, int(primitive["indices"]))
	if positions == null or normals == null or indices == null:
		return null
	var tangents = _accessor(doc, buffers, int(attributes["TANGENT"])) if attributes.has("TANGENT") else null
	var curvature = _accessor(doc, buffers, int(attributes["_MEAN_CURVATURE"])) if attributes.has("_MEAN_CURVATURE") else null
	var n = positions.size() / 3
	var vertex = PoolVector3Array()
	var normal = PoolVector3Array()
	var uv2 = PoolVector2Array()
	var tangent = PoolRealArray()
	vertex.resize(n)
	normal.resize(n)
	uv2.resize(n)
	for i in range(n):
		vertex[i] = Vector3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2])
		normal[i] = Vector3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2])
		uv2[i] = Vector2(curvature[i] if curvature != null else 0.0, 0.0)
	if tangents != null:
		tangent.resize(4 * n)
		for i in range(4 * n):
			tangent[i] = tangents[i]
	# glTF's front faces wind counter-clockwise, Godot 3's clockwise: each triangle is reversed.
	var index = PoolIntArray()
	index.resize(indices.size())
	for t in range(indices.size() / 3):
		index[3 * t] = indices[3 * t]
		index[3 * t + 1] = indices[3 * t + 2]
		index[3 * t + 2] = indices[3 * t + 1]
	for i in indices:
		if i >= n:
			return _fail("index %d past the %d vertices" % [i, n])
	var arrays = []
	arrays.resize(Mesh.ARRAY_MAX)
	arrays[Mesh.ARRAY_VERTEX] = vertex
	arrays[Mesh.ARRAY_NORMAL] = normal
	arrays[Mesh.ARRAY_TEX_UV2] = uv2
	if tangents != null:
		arrays[Mesh.ARRAY_TANGENT] = tangent
	arrays[Mesh.ARRAY_INDEX] = index
	var mesh = ArrayMesh.new()
	# Full-precision vertices: Godot compresses normals and tangents to 8 bits by default.
	mesh.add_surface_from_arrays(Mesh.PRIMITIVE_TRIANGLES, arrays, [], 0)
	return mesh
