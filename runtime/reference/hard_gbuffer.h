#pragma once
// The purpose-built hard-case G-buffer (issue #5 section 3), shared by the GPU hard-case tests
// and the reference's own: every degenerate input a G-buffer can hold appears on some pixel.
#include "gbuffer_images.h"

namespace stylrun {

// 16 x 16. Normals over a smooth bump, with every (x + 3y) % 9 == 0..4 pixel replaced by: a normal
// 1e-4 beyond unit length, a zero normal, a NaN normal, one facing away (0, 0, -1), one exactly
// grazing (1, 0, 0). Pixel (0, 0) is background. Depth jumps from 2 to 5 between columns 7 and 8;
// back faces (depth 2.5) only on the left half. Positions are a 0.1-spaced grid with one NaN
// pixel (3, 5); tangents are unit, zero (every pixel with y == 9) or NaN (pixel (6, 9)).
GBufferImages hard_gbuffer();

// A style reaching every node kind on it: every parametrization, constants 0 and 1 through every
// operator, linear and stepped maps, offset and texture by plain noise, and both LIC fields (the
// tangent one reads the zero and NaN tangents).
extern const char* const kEveryNodeStyle;

}  // namespace stylrun
