#pragma once
// The distances to contours from their definitions in docs/style-format.md ("Distance to
// contours", "Beyond the silhouette"), in double precision: the contour pixels by the documented
// rule, an exact Euclidean distance transform that keeps each pixel's nearest site (Felzenszwalb
// and Huttenlocher 2004, the separable lower envelope of parabolas, in integer arithmetic), the
// centre-line pixels from that exact c(p) and their own exact transform, and the values of
// `contour`, `outside` and `sculpt` in pixels at 1080 lines. Written from the text, not from the
// jump flood or its GLSL: it is what the flood's error is measured against.
//
// Where several seeds are equally near, which one is named is left to the envelope's order (in a
// column the seed above, then across columns whichever parabola the envelope kept at the tie):
// any of them is a nearest site, the distance is exact either way. The centre line reads c(p), so
// at such ties it may differ by a pixel from another exact transform's or from the flood's.
#include <cstdint>
#include <limits>
#include <vector>

#include "gbuffer_reference.h"

namespace independent {

// A pixel's nearest seed and its distance in pixels between centres; (-1, -1) and an infinite
// distance where the mask has no seed.
struct NearestSite {
  int x = -1, y = -1;
  double distance = std::numeric_limits<double>::infinity();
  bool found() const { return x >= 0; }
};

// The exact nearest-site transform of `seeds` (width * height, row 0 at the top, non-zero: a
// seed), in O(width * height). Squared distances are integers and compared exactly.
std::vector<NearestSite> exact_nearest_sites(int width, int height, const std::vector<uint8_t>& seeds);
// The same by comparing every pixel with every seed (the first nearest in row order): for tests.
std::vector<NearestSite> brute_force_nearest_sites(int width, int height, const std::vector<uint8_t>& seeds);

// The documented contour pixels of the frame: covered (normal alpha > 0.5) with a 4-neighbour
// inside the image that is uncovered or covered across a depth jump |d_q - d_p| > 0.05 d_p. A
// depth that is not finite, or a frame without a depth image, makes no jump.
std::vector<uint8_t> contour_pixels(const GBufferImages& g);
// The centre-line pixels given each pixel's nearest contour pixel (the exact one, or a flood's):
// covered p with a covered 4-neighbour q, no depth jump from p, |c(p) - c(q)| > max(2, 1.5 |p - c(p)|).
std::vector<uint8_t> centre_line_pixels(const GBufferImages& g, const std::vector<NearestSite>& to_contour);

// Everything the three parametrizations read, for one frame; distances in pixels.
struct DistanceFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> covered, contour, centre_line;
  std::vector<NearestSite> to_contour, to_centre_line;  // c(p) and m(p)
  const NearestSite& c(int x, int y) const { return to_contour[static_cast<size_t>(y) * width + x]; }
  const NearestSite& m(int x, int y) const { return to_centre_line[static_cast<size_t>(y) * width + x]; }
  // D(p, c(p)) in pixels at 1080 lines; infinite where no contour pixel is within `reach` (the
  // same unit: quality.distance_max or its default).
  double contour_distance(int x, int y, double reach) const;
};
DistanceFrame distance_frame(const GBufferImages& g);

// pixels * 1080 / H
double at_1080_lines(double pixels, int height);
// min(D(p, c(p)) / contour_width, 1), read at p (outside the object: at c(p), which gives 0).
double contour_at(const DistanceFrame& f, int x, int y, double contour_width, double reach);
// 0 on the object; D(p, c(p)) / extend beyond it up to the extend (and the reach), 1 farther.
double outside_at(const DistanceFrame& f, int x, int y, double extend, double reach);
// Whether an uncovered pixel is drawn by a layer with this extend: a contour pixel within both.
bool within_extend(const DistanceFrame& f, int x, int y, double extend, double reach);
// d_c / (d_c + d_m), d_c = min(D(p, c(p)), R), d_m = min(D(p, m(p)), R); 0 where d_c = 0.
double sculpt_at(const DistanceFrame& f, int x, int y, double reach);

}  // namespace independent
