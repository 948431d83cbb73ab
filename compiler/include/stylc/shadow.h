#pragma once
// shadow(L): the shadow map's conventions, shared by the compiler (its pass and the manifest's
// defaults), stylrun (which fills the matrix), and the CPU twin (docs/style-format.md, "Cast
// shadows"; docs/manifest.md, the `shadow_matrix` semantic).
//
// The map of light L is an orthographic view along -l fitted to the object's bounding sphere
// (c, r): x and y span [-r, r] around c, and depth z runs from 0 at c + r l (the sphere's point
// nearest the light) to 1 at c - r l. Texel (i, j) of an N x N map covers clip x in
// [2i/N - 1, 2(i+1)/N - 1] (likewise j and y) and holds 1 - z of the nearest front face drawn
// there, 0 where none is (the clear value: nothing there can cast a shadow).
#include <array>

#include "stylc/style.h"

namespace stylc {

// Column-major, as GLSL's mat4 and the std140 block hold it: element [col * 4 + row].
using ShadowMatrix = std::array<double, 16>;

// Model (= world) space to the light's clip space, for the unit light direction `toward_light`
// and the bounding sphere. The light's x axis is normalize(up x l) with up = +Y, or +Z when l is
// within 0.1 degree of +-Y; its y axis is x x l, down the map as Vulkan's rows go down (so a face
// counter-clockwise seen from the light is counter-clockwise in the map, as the camera's
// projection flips Y for the same reason). An OpenGL engine, whose rows go up, negates row 1.
ShadowMatrix shadow_matrix(const std::array<double, 3>& toward_light, const std::array<double, 3>& center, double radius);

// The percentage-closer filter's radius in texels: 0 (none), 1 (pcf3) or 2 (pcf5).
int shadow_filter_radius(Quality::ShadowFilter filter);

}  // namespace stylc
