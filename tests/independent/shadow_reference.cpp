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

RayScene::RayScene(const Triangles& mesh) {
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
  if (!(n[0] * l[0] + n[1] * l[1] + n[2] * l[2] > 0)) return 0;
  return occluded(p, l, tnear) ? 0 : 1;
}

}  // namespace independent
