"""An evaluated Blender mesh as the G-buffer pass draws it: one vertex per triangle corner.

Corner normals are Blender's (smooth, flat or custom split normals, as the viewport shades).
Tangents come from the first UV map (MikkTSpace) and the mean curvature from a float attribute
named `_MEAN_CURVATURE` (what stylrun --export-mesh writes); a style that needs one the mesh
lacks is refused for that object.
"""
import array
import math

from mathutils import Vector

from .lights import STYLE_FROM_BLENDER
from .manifest import Refusal

CURVATURE_ATTRIBUTE = "_MEAN_CURVATURE"
# A mesh with more triangle corners (3 per triangle) than this is refused rather than copied for
# the GPU: about 200 MB of vertex data, and seconds of Python per copy.
MAX_CORNERS = 6_000_000


class MeshData:
    def __init__(self):
        self.count = 0
        self.position = None  # float arrays, flat, 3 (4 for the tangent) per corner
        self.normal = None
        self.tangent = None
        self.mean_curvature = None
        self.sphere = (0.0, 0.0, 0.0, 1.0)  # style model space: centre, 1 / radius


def _get(collection, attribute, count, width, kind="f"):
    out = array.array(kind, bytes(array.array(kind).itemsize * count * width))
    collection.foreach_get(attribute, out)
    return out


def _gather(values, index, width):
    out = array.array("f")
    for i in index:
        out.extend(values[i * width : (i + 1) * width])
    return out


def _bounding_sphere(position):
    """stylrun's object sphere: the box's centre in style space, the largest vertex distance."""
    if not position:
        return (0.0, 0.0, 0.0, 1.0)
    m = STYLE_FROM_BLENDER
    pts = [m @ Vector(position[i : i + 3]) for i in range(0, len(position), 3)]
    lo = [min(p[k] for p in pts) for k in range(3)]
    hi = [max(p[k] for p in pts) for k in range(3)]
    c = [(lo[k] + hi[k]) * 0.5 for k in range(3)]
    r = max(math.dist(c, p) for p in pts)
    return (c[0], c[1], c[2], 1.0 / r if r > 0 else 1.0)


def read(obj_eval, needs):
    """MeshData of an evaluated mesh object (needs: a subset of {"tangent", "mean_curvature"})."""
    me = obj_eval.to_mesh()
    try:
        me.calc_loop_triangles()
        corners = len(me.loop_triangles) * 3
        if corners > MAX_CORNERS:
            raise Refusal("%d triangle corners, over the add-on's %d" % (corners, MAX_CORNERS))
        me.calc_normals_split()
        loop_count, vertex_count = len(me.loops), len(me.vertices)
        tri_loops = _get(me.loop_triangles, "loops", corners, 1, "i")
        loop_vertex = _get(me.loops, "vertex_index", loop_count, 1, "i")
        co = _get(me.vertices, "co", vertex_count, 3)
        normals = _get(me.loops, "normal", loop_count, 3)
        corner_vertex = [loop_vertex[i] for i in tri_loops]
        d = MeshData()
        d.count = corners
        d.position = _gather(co, corner_vertex, 3)
        d.normal = _gather(normals, tri_loops, 3)
        d.sphere = _bounding_sphere(co)
        if "tangent" in needs:
            if not me.uv_layers:
                raise Refusal(
                    "the style reads tangents (a G-buffer 'tangent'), which need a UV map; the mesh has none"
                )
            me.calc_tangents()
            t = _get(me.loops, "tangent", loop_count, 3)
            sign = _get(me.loops, "bitangent_sign", loop_count, 1)
            d.tangent = array.array("f")
            for i in tri_loops:
                d.tangent.extend(t[i * 3 : i * 3 + 3])
                d.tangent.append(sign[i])
        if "mean_curvature" in needs:
            attr = me.attributes.get(CURVATURE_ATTRIBUTE)
            if attr is None or attr.data_type != "FLOAT" or attr.domain not in ("POINT", "CORNER"):
                raise Refusal(
                    "the style reads the mesh's mean curvature (quality.curvature_estimator: mesh), which "
                    "needs a float point attribute '%s'; the mesh has none (use the stencil estimator)"
                    % CURVATURE_ATTRIBUTE
                )
            values = _get(attr.data, "value", len(attr.data), 1)
            d.mean_curvature = _gather(values, corner_vertex if attr.domain == "POINT" else tri_loops, 1)
        return d
    finally:
        obj_eval.to_mesh_clear()
