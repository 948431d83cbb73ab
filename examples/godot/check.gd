# Compiles each Godot shader given (stylc --target godot) as Godot does when a game loads it, and
# draws each once, so that both Godot's parser and the driver's GLSL compiler see it. Godot prints
# what it refuses on standard error as "SHADER ERROR"; each shader's name is printed there first,
# so an error follows the file it is in. run.sh turns any SHADER ERROR into exit status 1.
#
#   examples/godot/run.sh check.gd SHADER...
extends SceneTree

# A path as the caller gave it: Godot runs in the project's folder, run.sh says where the caller was.
func _absolute(path):
	if path.is_abs_path() or OS.get_environment("STYLC_CALLER_DIR") == "":
		return path
	return OS.get_environment("STYLC_CALLER_DIR").plus_file(path)

func _init():
	call_deferred("_run")

func _run():
	var list = Array(OS.get_cmdline_args())
	var files = list.slice(list.find("--") + 1, list.size() - 1) if list.find("--") >= 0 else []
	var viewport = Viewport.new()
	viewport.size = Vector2(32, 32)
	viewport.render_target_update_mode = Viewport.UPDATE_ALWAYS
	get_root().add_child(viewport)
	var camera = Camera.new()
	camera.translation = Vector3(0, 0, 3)
	viewport.add_child(camera)
	camera.current = true
	for given in files:
		var path = _absolute(given)
		var file = File.new()
		if file.open(path, File.READ) != OK:
			printerr("check.gd: error: cannot read " + path)
			quit(1)
			return
		printerr("check.gd: compiling " + path)
		var shader = Shader.new()
		shader.code = file.get_as_text()
		file.close()
		var material = ShaderMaterial.new()
		material.shader = shader
		var instance = MeshInstance.new()
		instance.mesh = SphereMesh.new()
		instance.material_override = material
		viewport.add_child(instance)
	yield(VisualServer, "frame_post_draw")
	yield(VisualServer, "frame_post_draw")
	printerr("check.gd: drew %d shaders" % files.size())
	quit(0)
