"""Style space (Y up, as glTF and stylrun) against Blender's (Z up), and the lights a style reads.

A style's world and model spaces are Y-up; Blender's are Z-up. The glTF importer's convention is
kept: style (x, y, z) is Blender (x, -z, y), so a mesh exported by stylrun and imported into
Blender, lit by the style's lights, looks as it does in stylrun.
"""
from mathutils import Matrix, Vector

# Blender from style space, and back.
BLENDER_FROM_STYLE = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))
STYLE_FROM_BLENDER = BLENDER_FROM_STYLE.transposed()


def sun_lamps(depsgraph):
    """{name: (Blender world direction toward the light, strength)} of every visible sun lamp.

    A lamp binds to the style light of its object's name (or its light data's name)."""
    suns = {}
    for inst in depsgraph.object_instances:
        obj = inst.object
        if obj.type != "LIGHT" or obj.data.type != "SUN":
            continue
        # A sun shines along its local -Z: toward it is +Z.
        toward = (inst.matrix_world.to_3x3() @ Vector((0, 0, 1))).normalized()
        for name in (obj.name, obj.original.name, obj.data.name):
            suns.setdefault(name, (toward, obj.data.energy))
    return suns


def view_lights(manifest, view_matrix, suns):
    """{style light name: (view-space unit direction toward it, intensity)} for the uniforms."""
    rotation = view_matrix.to_3x3()
    out = {}
    for member in (manifest.get("uniforms") or {}).get("members", []):
        if member["semantic"] != "light":
            continue
        name = member["light"]
        if name in suns:
            toward, intensity = suns[name]
        else:
            toward = BLENDER_FROM_STYLE @ Vector(member["world_direction"])
            intensity = member["intensity"]
        out[name] = ((rotation @ toward).normalized(), intensity)
    return out


def view_uniform(projection):
    """The manifest's `view` member from an OpenGL projection matrix."""
    if abs(projection[3][3]) > 0.5:  # orthographic: the half extents of the view volume
        return (1.0 / projection[0][0], 1.0 / projection[1][1], 1.0, 0.0)
    return (1.0 / projection[0][0], 1.0 / projection[1][1], 0.0, 0.0)
