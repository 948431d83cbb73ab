#pragma once
// Triangle meshes in model space, the input of the G-buffer pass.
//
// Conventions, shared by every loader and the built-ins:
//  * triangles are counter-clockwise when seen from the front (outside);
//  * normals are unit length; tangents are unit length and orthogonal to the normal, with
//    w = +-1 such that w * cross(normal, tangent) is the bitangent;
//  * uvs follow glTF: origin at the top-left of the texture, v growing downwards (OBJ's
//    bottom-left v is flipped on load). The tangent points along +u and the bitangent towards
//    -v (up in the texture), the glTF/MikkTSpace normal-map convention.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace stylrun {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // one per vertex (empty only before finish_mesh)
  std::vector<glm::vec4> tangents;  // one per vertex (empty only before finish_mesh)
  std::vector<glm::vec2> uvs;       // empty, or one per vertex
  std::vector<uint32_t> indices;    // triangle list
  // What the loader left out or changed, for the user to hear (lines and points it cannot
  // shade, say); never an error: those throw.
  std::vector<std::string> warnings;
  // The scale apply_surface_scale smoothed the normals at (mesh_smoothing.h), which the mean
  // curvature then reads too; 0: the mesh's own.
  double surface_scale = 0;

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
};

struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};

// The most a loaded mesh may hold, checked before anything that size is allocated: 48 bytes a
// vertex here (position, normal, tangent, uv) and as much again on the GPU, so about 1.6 GiB at
// the limit. Scanned meshes of ten million triangles fit.
constexpr size_t kMaxMeshVertices = size_t{1} << 24;
constexpr size_t kMaxMeshTriangles = size_t{1} << 24;

// What a loader does for a mesh file that brings no normals. `standard` follows each format:
// glTF 2.0 asks for flat normals (one per face), OBJ has no rule and gets smooth ones.
enum class MissingNormals { standard, flat, smooth };

struct MeshOptions {
  MissingNormals missing_normals = MissingNormals::standard;
};

// "builtin:sphere|torus|knot|plane", or a .gltf/.glb/.obj file (by extension, ignoring case).
// The result is finished (see finish_mesh). Throws stylrun::Error with the source named.
Mesh load_mesh(const std::string& source, const MeshOptions& options = {});

// All nodes of the default scene (else of the first scene, else every root node), all
// triangle primitives (lists, strips and fans; indexed or not), node transforms applied:
// positions by the world matrix, normals by its inverse transpose, tangents by its linear
// part; mirroring transforms flip the winding and the tangent sign so fronts stay fronts.
// Texture coordinates are kept only when every primitive has TEXCOORD_0 (tangents are derived
// from them per primitive before they are dropped). Sparse accessors, morph targets at their
// default weights (the node's, else the mesh's) and double-sided materials (each triangle
// also facing the other way) are applied; lines and points are skipped with a warning. A
// primitive without NORMAL gets flat normals (the spec), or smooth ones on request.
// docs/gltf.md lists the loader's conformance feature by feature.
Mesh load_gltf(const std::filesystem::path& path, const MeshOptions& options = {});
// The same scene as load_gltf, one object per triangle primitive of each node (in world space,
// finished), with the node's name (or "node N") and the primitive's material, and the scene's
// directional lights (KHR_lights_punctual): for scenes, whose materials are bound to styles and
// whose lights replace the styles' lights of the same name (docs/scenes.md).
struct GltfObject {
  std::string node;
  std::string material;     // the glTF material's name ("" when unnamed or none)
  int material_index = -1;  // -1: the primitive has no material
  Mesh mesh;
};
struct GltfLight {
  std::string name;       // the light's name, or "light N"
  glm::vec3 toward{0.0f}; // world-space unit direction toward the light (its node's +Z)
};
struct GltfScene {
  std::vector<GltfObject> objects;
  std::vector<GltfLight> lights;
  std::vector<std::string> warnings;
};
GltfScene load_gltf_scene(const std::filesystem::path& path, const MeshOptions& options = {});
// Wavefront OBJ: v/vt/vn and polygonal f (fan-triangulated), negative indices allowed;
// normals are kept only when every face corner has one, likewise uvs; without them the
// normals are smooth (standard) or flat.
Mesh load_obj(const std::filesystem::path& path, const MeshOptions& options = {});

// A finished mesh as one self-contained glTF 2.0 file (buffer embedded): positions, normals,
// tangents, indices, and the per-vertex mean curvature (mesh_curvature.h) as the attribute
// _MEAN_CURVATURE (no texture coordinates: stylc reads none). Loading it back draws the same. `stylrun --export-mesh`: what a client
// draws to compare with stylrun. Throws stylrun::Error.
void save_gltf(const Mesh& mesh, const std::filesystem::path& path);

// Built-ins with analytic normals and tangents (w = +1), all centred on the origin:
//   sphere  unit radius UV sphere, 128 x 64 segments, poles on +-Y;
//   torus   ring radius 1, tube radius 0.4, lying in the XZ plane;
//   knot    (2,3) torus knot tube (ring 1, amplitude 0.4, tube 0.25) around +Y, its tangent
//           along the tube;
//   plane   the square [-1,1]^2 in the XY plane, facing +Z (the default camera).
Mesh make_builtin(std::string_view name);
std::vector<std::string> builtin_mesh_names();

// Makes a freshly loaded mesh safe to render, naming `what` in every error:
// throws on no triangles, index out of range, non-finite positions/uvs or attribute arrays of
// the wrong length; drops degenerate triangles (throws if none remain); replaces zero or
// non-finite normals by computed ones; computes missing normals and tangents; re-orthogonalises
// given tangents against the normals.
void finish_mesh(Mesh& mesh, const std::string& what);

// Removes triangles with a repeated index or (nearly) collinear corners; returns how many.
size_t remove_degenerate_triangles(Mesh& mesh);

// Angle-weighted vertex normals (each face contributes its unit normal times the corner
// angle). Vertices at exactly the same position share the result, so UV seams and per-face
// vertex splits stay smooth; a mesh that wants hard edges must bring its own normals.
void compute_smooth_normals(Mesh& mesh);

// One vertex per triangle corner, each with its face's normal (glTF's rule for meshes without
// normals). Degenerate faces get a zero normal, which finish_mesh drops with the face.
void make_flat_normals(Mesh& mesh);

// Tangents from uvs: per-triangle tangents and bitangents accumulated per vertex, then
// Gram-Schmidt against the normal; the sign w from the bitangent's side. Needs normals.
// Fallback (no uvs, or a vertex whose uv triangles are all degenerate): tangent =
// normalize(cross(+Y, n)), or normalize(cross(+X, n)) where |n.y| > 0.99 (n nearly along
// +-Y), and w = +1. This is continuous except around the +-Y poles and points "around" the
// Y axis, which suits turntable-style views.
void compute_tangents(Mesh& mesh);

// A sphere around all positions: the centre of the axis-aligned bounds and the largest
// distance from it. Not minimal (Ritter or Welzl would be tighter) but deterministic and exact
// for the symmetric built-ins, which keeps the auto-framed camera predictable.
BoundingSphere bounding_sphere(const Mesh& mesh);

}  // namespace stylrun
