// Parametric built-in meshes. Each surface gives its position, analytic unit normal and unit
// tangent along +u at (u, v) in [0,1]^2; the parametrisations are chosen so that
// cross(dP/du, dP/dv) points outwards (counter-clockwise fronts with the grid's winding) and
// the bitangent cross(n, t) points along dP/dv, hence w = +1 everywhere. Mesh v is 1 - v so
// that v = 0 is the top of the texture, as mesh.h prescribes.
#include <cmath>
#include <functional>
#include <numbers>

#include "stylrun/error.h"
#include "stylrun/mesh.h"

namespace stylrun {
namespace {

constexpr float kTau = 2.0f * std::numbers::pi_v<float>;

struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 tangent;
};

// (nu + 1) x (nv + 1) vertices: the seam column is duplicated so uvs stay continuous.
Mesh grid(uint32_t nu, uint32_t nv, const std::function<SurfacePoint(float u, float v, uint32_t i, uint32_t j)>& f) {
  Mesh mesh;
  for (uint32_t j = 0; j <= nv; ++j) {
    for (uint32_t i = 0; i <= nu; ++i) {
      const float u = static_cast<float>(i) / nu, v = static_cast<float>(j) / nv;
      const SurfacePoint s = f(u, v, i, j);
      mesh.positions.push_back(s.position);
      mesh.normals.push_back(s.normal);
      mesh.tangents.emplace_back(s.tangent, 1.0f);
      mesh.uvs.emplace_back(u, 1.0f - v);
    }
  }
  const uint32_t row = nu + 1;
  for (uint32_t j = 0; j < nv; ++j) {
    for (uint32_t i = 0; i < nu; ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

// Elevation runs from the south pole (v = 0) to the north pole; azimuth turns from +Z towards
// +X like the orbit camera's. The pole rows are exact points, so their zero-area triangles are
// dropped by finish_mesh.
Mesh sphere() {
  constexpr uint32_t kAzimuthSegments = 128, kElevationSegments = 64;
  return grid(kAzimuthSegments, kElevationSegments, [](float u, float v, uint32_t, uint32_t j) {
    const float azimuth = kTau * u;
    const float elevation = std::numbers::pi_v<float> * (v - 0.5f);
    const float ce = (j == 0 || j == kElevationSegments) ? 0.0f : std::cos(elevation);
    const float se = j == 0 ? -1.0f : j == kElevationSegments ? 1.0f : std::sin(elevation);
    const glm::vec3 p(ce * std::sin(azimuth), se, ce * std::cos(azimuth));
    // d/d(azimuth) up to the factor cos(elevation), so it stays defined at the poles.
    const glm::vec3 t(std::cos(azimuth), 0.0f, -std::sin(azimuth));
    return SurfacePoint{p, p, t};
  });
}

Mesh torus() {
  constexpr float kRing = 1.0f, kTube = 0.4f;
  return grid(128, 48, [](float u, float v, uint32_t, uint32_t) {
    const float around = kTau * u, tube = kTau * v;
    const glm::vec3 radial(std::sin(around), 0.0f, std::cos(around));
    const glm::vec3 n = std::cos(tube) * radial + glm::vec3(0.0f, std::sin(tube), 0.0f);
    const glm::vec3 p = kRing * radial + kTube * n;
    const glm::vec3 t(std::cos(around), 0.0f, -std::sin(around));
    return SurfacePoint{p, n, t};
  });
}

// Centre line c(s) = ((R + a cos qs) sin ps, a sin qs, (R + a cos qs) cos ps). The tube frame
// is not Frenet's (undefined where the curvature vanishes, and twisting with the torsion) but
// the curve tangent T with world +Y orthogonalised against it: T always runs mostly along the
// ring, so the frame never degenerates, and it twists little, so the u lines stay within 8
// degrees of T. The tangent is T itself, the direction along the tube. A tube of constant
// radius has the offset direction as its exact normal. Strands come no closer than 2a = 0.8
// and the curvature radius stays above 0.76, so a tube of 0.25 neither touches nor folds.
Mesh knot() {
  constexpr float kRing = 1.0f, kAmplitude = 0.4f, kTube = 0.25f;
  constexpr float kP = 2.0f, kQ = 3.0f;
  return grid(512, 32, [](float u, float v, uint32_t, uint32_t) {
    const float s = kTau * u;
    // Going round the tube clockwise about T makes cross(dP/du, dP/dv) point outwards.
    const float phi = -kTau * v;
    const float r = kRing + kAmplitude * std::cos(kQ * s);
    const float dr = -kAmplitude * kQ * std::sin(kQ * s);
    const glm::vec3 radial(std::sin(kP * s), 0.0f, std::cos(kP * s));
    const glm::vec3 around(std::cos(kP * s), 0.0f, -std::sin(kP * s));  // d(radial)/ds / p
    const glm::vec3 c = r * radial + glm::vec3(0.0f, kAmplitude * std::sin(kQ * s), 0.0f);
    const glm::vec3 dc = dr * radial + r * kP * around + glm::vec3(0.0f, kAmplitude * kQ * std::cos(kQ * s), 0.0f);
    const glm::vec3 t = glm::normalize(dc);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const glm::vec3 nrm = glm::normalize(up - t * glm::dot(t, up));
    const glm::vec3 bin = glm::cross(t, nrm);
    const glm::vec3 n = std::cos(phi) * nrm + std::sin(phi) * bin;
    return SurfacePoint{c + kTube * n, n, t};
  });
}

Mesh plane() {
  return grid(1, 1, [](float u, float v, uint32_t, uint32_t) {
    return SurfacePoint{glm::vec3(2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)};
  });
}

}  // namespace

std::vector<std::string> builtin_mesh_names() { return {"sphere", "torus", "knot", "plane"}; }

Mesh make_builtin(std::string_view name) {
  Mesh mesh;
  if (name == "sphere") {
    mesh = sphere();
  } else if (name == "torus") {
    mesh = torus();
  } else if (name == "knot") {
    mesh = knot();
  } else if (name == "plane") {
    mesh = plane();
  } else {
    std::string known;
    for (const std::string& n : builtin_mesh_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown built-in mesh \"builtin:" + std::string(name) + "\" (known: " + known + ")");
  }
  finish_mesh(mesh, "builtin:" + std::string(name));
  return mesh;
}

}  // namespace stylrun
