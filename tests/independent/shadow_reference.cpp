#include "shadow_reference.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace independent {

Triangles uv_sphere(double radius, int rings, int segments) {
  Triangles t;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      t.vertices.push_back({static_cast<float>(radius * std::sin(theta) * std::cos(phi)),
                            static_cast<float>(radius * std::cos(theta)),
                            static_cast<float>(radius * std::sin(theta) * std::sin(phi))});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, b = a + segments + 1;
      t.indices.insert(t.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return t;
}

namespace {

// Occluded rays: a hit counts only on a triangle turned toward the light, counter-clockwise seen
// from it (a glTF front face): a ray meets the mesh's back faces only after it has entered the
// mesh through a front face, or when it starts on the far side of a terminator, where the
// shading normal faces the light and the flat triangle does not (docs/style-format.md).
void front_faces_only(const RTCFilterFunctionNArguments* args) {
  const auto* mesh = static_cast<const Triangles*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const auto& a = mesh->vertices[mesh->indices[prim * 3]];
    const auto& b = mesh->vertices[mesh->indices[prim * 3 + 1]];
    const auto& c = mesh->vertices[mesh->indices[prim * 3 + 2]];
    const double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, f[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
    const double d = n[0] * RTCRayN_dir_x(args->ray, args->N, i) + n[1] * RTCRayN_dir_y(args->ray, args->N, i) +
                     n[2] * RTCRayN_dir_z(args->ray, args->N, i);
    if (!(d > 0)) args->valid[i] = 0;
  }
}

}  // namespace

RayScene::RayScene(const Triangles& mesh) : mesh_(mesh) {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) throw std::runtime_error("Embree: rtcNewDevice failed");
  RTCScene scene = rtcNewScene(device);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) v[i * 3 + c] = mesh.vertices[i][c];
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), mesh.indices.size() / 3));
  for (size_t i = 0; i < mesh.indices.size(); ++i) idx[i] = mesh.indices[i];
  rtcSetGeometryUserData(geom, &mesh_);
  rtcSetGeometryOccludedFilterFunction(geom, front_faces_only);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  device_ = device;
  scene_ = scene;
}

RayScene::~RayScene() {
  rtcReleaseScene(static_cast<RTCScene>(scene_));
  rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

bool RayScene::occluded(const std::array<double, 3>& o, const std::array<double, 3>& d, double tnear) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = static_cast<float>(o[0]);
  ray.org_y = static_cast<float>(o[1]);
  ray.org_z = static_cast<float>(o[2]);
  ray.dir_x = static_cast<float>(d[0]);
  ray.dir_y = static_cast<float>(d[1]);
  ray.dir_z = static_cast<float>(d[2]);
  ray.tnear = static_cast<float>(tnear);
  ray.tfar = std::numeric_limits<float>::infinity();
  ray.mask = ~0u;
  rtcOccluded1(static_cast<RTCScene>(scene_), &context, &ray);
  return ray.tfar < 0;  // Embree sets it to -inf on a hit
}

double RayScene::visibility(const std::array<double, 3>& p, const std::array<double, 3>& n, const std::array<double, 3>& l,
                            double tnear) const {
  if (!(n[0] * l[0] + n[1] * l[1] + n[2] * l[2] > 1e-4)) return 0;  // docs: n . l <= 1e-4 faces away
  return occluded(p, l, tnear) ? 0 : 1;
}

}  // namespace independent

