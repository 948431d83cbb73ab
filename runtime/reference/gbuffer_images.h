#pragma once
// G-buffer images on the host, as read back from the GPU (or built by a test): the input of the
// CPU reference. Layouts follow docs/manifest.md; an image a style does not use stays empty.
#include <cstddef>
#include <vector>

namespace stylrun {

// A light's shadow map as its shadow pass drew it (stylc/shadow.h): size x size texels, row j
// holding clip y in [2j/size - 1, 2(j+1)/size - 1], each 1 - z of the nearest front face, 0 where none.
struct ShadowMapImage {
  int light = -1;  // Style::lights index
  int size = 0;
  std::vector<float> height;
};

struct GBufferImages {
  int width = 0;
  int height = 0;
  std::vector<float> normal;      // RGBA: view-space normal, coverage
  std::vector<float> depth;       // R: positive linear view depth
  std::vector<float> position;    // RGBA: model-space position, coverage
  std::vector<float> tangent;     // RGBA: view-space tangent, coverage
  std::vector<float> back_depth;  // R: depth of the farthest back face
  std::vector<float> mean_curvature;  // R: the mesh's mean curvature, 1 / model units
  std::vector<ShadowMapImage> shadows;  // one per shadow pass

  size_t pixel(int x, int y) const { return static_cast<size_t>(y) * width + x; }
  bool covered(int x, int y) const { return !normal.empty() && normal[pixel(x, y) * 4 + 3] > 0.5f; }
};

}  // namespace stylrun
