#pragma once
// G-buffers computed exactly by ray casting simple shapes, for tests that need known normals,
// depths and curvature without a rasterizer (and for purpose-built hard cases).
#include "gbuffer_images.h"

namespace stylrun {

struct AnalyticCamera {
  int width = 256;
  int height = 256;
  double tan_half_fov_y = 0.2679491924311227;  // 30 degrees
};

// A sphere of `radius` centred on the view axis at `distance` (model space = view space shifted
// so the centre is the origin). Every image is filled, so any style can be evaluated on it, and
// the shadow maps of lights 0 to kAnalyticShadowLights - 1 (the sphere casts no shadow on itself).
inline constexpr int kAnalyticShadowLights = 4, kAnalyticShadowSize = 256;
GBufferImages sphere_gbuffer(const AnalyticCamera& cam, double radius, double distance);

}  // namespace stylrun
