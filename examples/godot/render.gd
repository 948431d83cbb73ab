# Renders a compiled style (stylc STYLE.yaml --target godot) with Godot 3 and writes the image as
# a PNG, like stylgl does with OpenGL and render.mjs with three.js:
#
#   xvfb-run -a godot3 --path examples/godot --audio-driver Dummy --video-driver GLES3 -s render.gd \
#     -- --manifest STYLE.json --mesh MESH.gltf --view VIEW.json --size WxH -o OUT.png
#
# MESH.gltf and VIEW.json: stylrun STYLE.yaml --export-mesh MESH.gltf --export-view VIEW.json.
# What a Godot game copies is stylc_material.gd (the material, the atlas and the uniforms from the
# camera and the lights) and, for meshes loaded at run time, gltf_mesh.gd; this script only sets
# up stylrun's camera in an offscreen viewport and reads the image back.
# Exit status 1 on errors (Godot's own shader errors included), 2 on usage errors.
extends SceneTree

const GltfMesh = preload("res://gltf_mesh.gd")
const StylcMaterial = preload("res://stylc_material.gd")

var args = {}
var viewport
var failed = false

# A path as the caller gave it: Godot runs in the project's folder, run.sh says where the caller was.
func _absolute(path):
	if path.is_abs_path() or OS.get_environment("STYLC_CALLER_DIR") == "":
		return path
	return OS.get_environment("STYLC_CALLER_DIR").plus_file(path)

func _init():
	# Godot passes its own arguments too; the script's come after "--", as option-value pairs.
	var list = Array(OS.get_cmdline_args())
	var i = list.find("--") + 1
	while i > 0 and i + 1 < list.size():
		args[list[i]] = _absolute(list[i + 1]) if list[i] in ["--manifest", "--mesh", "--view", "-o"] else list[i + 1]
		i += 2
	for k in ["--manifest", "--mesh", "--view", "-o"]:
		if not args.has(k):
			printerr("usage: godot3 -s render.gd -- --manifest M --mesh G --view V [--size WxH] -o OUT.png (missing %s)" % k)
			quit(2)
			return
	call_deferred("_run")

func _fail(message):
	printerr("render.gd: error: " + str(message))
	failed = true
	quit(1)

func _read_json(path):
	var file = File.new()
	if file.open(path, File.READ) != OK:
		return null
	var parsed = JSON.parse(file.get_as_text())
	file.close()
	return parsed.result if parsed.error == OK else null

func _row_major(rows):
	# view.json's matrices are row-major: rows[r][c]. Godot's Transform has basis columns.
	var basis = Basis(Vector3(rows[0][0], rows[1][0], rows[2][0]), Vector3(rows[0][1], rows[1][1], rows[2][1]),
			Vector3(rows[0][2], rows[1][2], rows[2][2]))
	return Transform(basis, Vector3(rows[0][3], rows[1][3], rows[2][3]))

func _run():
	var size = Vector2(512, 512)
	if args.has("--size"):
		var wh = args["--size"].split("x")
		size = Vector2(int(wh[0]), int(wh[1]))
		if wh.size() != 2 or size.x <= 0 or size.y <= 0 or size.x > 4096 or size.y > 4096:
			printerr("render.gd: bad --size")
			quit(2)
			return
	var style = StylcMaterial.new()
	if not style.load_style(args["--manifest"]):
		return _fail(style.error)
	var view = _read_json(args["--view"])
	if view == null:
		return _fail("cannot read the view " + args["--view"])

	var loader = GltfMesh.new()
	var mesh = loader.load_mesh(args["--mesh"])
	if mesh == null:
		return _fail(loader.error)

	# An offscreen viewport: HDR (a float colour buffer, so nothing is rounded to 8 bits before
	# the end), a transparent background for the coverage, no MSAA, no environment.
	viewport = Viewport.new()
	viewport.size = size
	viewport.hdr = true
	viewport.transparent_bg = true
	viewport.msaa = Viewport.MSAA_DISABLED
	viewport.render_target_update_mode = Viewport.UPDATE_ALWAYS
	viewport.render_target_v_flip = true
	get_root().add_child(viewport)
	var camera = Camera.new()
	camera.transform = _row_major(view["view_matrix"]).affine_inverse()
	# stylrun's projection is Vulkan's: P[1][1] = -1 / tan(fov_y / 2), depth in [0, 1] with
	# P[2][2] = f / (n - f) and P[2][3] = n f / (n - f).
	var p = view["projection_matrix"]
	if p[3][3] != 0.0:
		return _fail("only perspective views are drawn here")
	var near = p[2][3] / p[2][2]
	var far = p[2][3] / (p[2][2] + 1.0)
	camera.keep_aspect = Camera.KEEP_HEIGHT
	camera.set_perspective(rad2deg(2.0 * atan(1.0 / abs(p[1][1]))), near, far)
	viewport.add_child(camera)
	camera.current = true
	var instance = MeshInstance.new()
	instance.mesh = mesh
	instance.material_override = style.material
	viewport.add_child(instance)
	# The uniforms as a game sets them, from the camera and the mesh; stylrun's own values (in
	# view.json) are not read, so the comparison checks this path too.
	style.set_object(mesh)
	style.update(camera, size)

	yield(VisualServer, "frame_post_draw")
	yield(VisualServer, "frame_post_draw")
	if failed:
		return
	var data = viewport.get_texture().get_data()
	data.lock()
	var out = Image.new()
	out.create(int(size.x), int(size.y), false, Image.FORMAT_RGBA8)
	out.lock()
	for y in range(int(size.y)):
		for x in range(int(size.x)):
			out.set_pixel(x, y, _straight(data.get_pixel(x, y)))
	out.unlock()
	data.unlock()
	if out.save_png(args["-o"]) != OK:
		return _fail("cannot write " + args["-o"])
	quit(0)

# Godot blends in linear light onto the transparent background and then encodes sRGB, so a pixel
# holds encode(alpha * linear colour): the style's straight colour is encode(decode(c) / alpha).
# Rounded to 8 bits (set_pixel truncates).
func _straight(c):
	var a = c.a
	var out = Color(0, 0, 0, 0)
	if a > 0.0:
		out = Color(_encode(_decode(c.r) / a), _encode(_decode(c.g) / a), _encode(_decode(c.b) / a), a)
	return Color(min(out.r + 0.5 / 255.0, 1.0), min(out.g + 0.5 / 255.0, 1.0), min(out.b + 0.5 / 255.0, 1.0),
			min(out.a + 0.5 / 255.0, 1.0))

func _decode(v):
	v = clamp(v, 0.0, 1.0)
	return v / 12.92 if v < 0.04045 else pow((v + 0.055) / 1.055, 2.4)

func _encode(v):
	v = clamp(v, 0.0, 1.0)
	return v * 12.92 if v < 0.0031308 else 1.055 * pow(v, 1.0 / 2.4) - 0.055
