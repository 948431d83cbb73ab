# A compiled style (stylc STYLE.yaml --target godot) as a Godot 3 ShaderMaterial: what a game
# copies. load_style() reads the manifest, the shader and the atlas; set_object() gives the noise
# its object space from the mesh; update() turns the camera and the style's lights into the
# manifest's view-space uniforms, to be called whenever the camera moves (every frame, say).
#
#   var style = preload("res://stylc_material.gd").new()
#   if not style.load_style("res://toon.json"): push_error(style.error)
#   $Mesh.material_override = style.material
#   style.set_object($Mesh.mesh)
#   func _process(_delta): style.update($Camera, get_viewport().size)
extends Reference

var material = ShaderMaterial.new()
var manifest = {}
var error = ""

func _fail(message):
	error = message
	return false

static func _read_text(path):
	var file = File.new()
	if file.open(path, File.READ) != OK:
		return null
	var text = file.get_as_text()
	file.close()
	return text

func load_style(manifest_path):
	var text = _read_text(manifest_path)
	if text == null:
		return _fail("cannot read " + manifest_path)
	var parsed = JSON.parse(text)
	if parsed.error != OK or typeof(parsed.result) != TYPE_DICTIONARY:
		return _fail("%s:%d: %s" % [manifest_path, parsed.error_line, parsed.error_string])
	manifest = parsed.result
	if manifest.get("passes", []).size() != 1 or manifest["passes"][0].get("language") != "godot":
		return _fail(manifest_path + " is not one Godot material (stylc --target godot)")
	var base = manifest_path.get_base_dir()
	var code = _read_text(base.plus_file(manifest["passes"][0]["shader"]))
	if code == null:
		return _fail("cannot read " + manifest["passes"][0]["shader"])
	var shader = Shader.new()
	shader.code = code
	material.shader = shader
	if manifest.get("atlas") != null:
		if manifest["atlas"]["texel_format"] != "rgba8_unorm":
			return _fail("only 8-bit atlases are read here (quality.atlas_format: unorm8)")
		var image = Image.new()
		if image.load(base.plus_file(manifest["atlas"]["file"])) != OK:
			return _fail("cannot read the atlas " + manifest["atlas"]["file"])
		# The texels as they are: no filter, no mipmaps, no sRGB (flags 0); the shader reads them
		# with texelFetch. As float texels: Godot 3.2.3 on llvmpipe returned sRGB-decoded values
		# from an RGBA8 texture created with flags 0 (measured), float ones are read exactly.
		image.convert(Image.FORMAT_RGBAF)
		var atlas = ImageTexture.new()
		atlas.create_from_image(image, 0)
		for b in manifest["bindings"]:
			if b["resource"] == "atlas":
				material.set_shader_param(b["name"], atlas)
	for m in _members():
		if m["semantic"] == "param":
			material.set_shader_param(m["name"], float(m["default"]))
	return true

func _members():
	return manifest["uniforms"]["members"] if manifest.get("uniforms") != null else []

# The mesh's bounding sphere in model space, as stylrun computes it: the centre of its box, the
# largest distance of a vertex from there. Noise in object space is evaluated relative to it.
func set_object(mesh):
	var box = mesh.get_aabb()
	var center = box.position + box.size * 0.5
	var radius = 0.0
	for s in range(mesh.get_surface_count()):
		for v in mesh.surface_get_arrays(s)[Mesh.ARRAY_VERTEX]:
			radius = max(radius, v.distance_to(center))
	set_object_sphere(center, radius)

func set_object_sphere(center, radius):
	for m in _members():
		if m["semantic"] == "object":
			material.set_shader_param(m["name"], Plane(center.x, center.y, center.z, 1.0 / radius))

# Each light's unit direction toward it in view space with its intensity, the perspective view
# uniform (tan(fov_y / 2) * aspect, tan(fov_y / 2)) and the viewport size (docs/manifest.md).
# The lights are the style's, fixed in the world; a game that moves them changes world_direction.
func update(camera, size):
	var to_view = camera.get_camera_transform().basis.inverse()
	var t = tan(deg2rad(camera.fov) * 0.5)
	var lights = {}
	for l in manifest.get("lights", []):
		lights[l["name"]] = l
	for m in _members():
		var s = m["semantic"]
		if s == "light":
			var l = lights[m["light"]]
			var d = to_view.xform(Vector3(l["world_direction"][0], l["world_direction"][1], l["world_direction"][2])).normalized()
			material.set_shader_param(m["name"], Plane(d.x, d.y, d.z, l["intensity"]))
		elif s == "view":
			material.set_shader_param(m["name"], Plane(t * size.x / size.y, t, 0, 0))
		elif s == "viewport":
			material.set_shader_param(m["name"], Plane(size.x, size.y, 0, 0))
