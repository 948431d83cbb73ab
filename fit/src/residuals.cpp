#include "stylfit/residuals.h"

#include <algorithm>
#include <cmath>

namespace stylfit {

void find_flags(const std::vector<Sample>& samples, FitResult& result) {
  // The paint's noise: the median absolute residual (robust to the region being looked for).
  std::vector<float> all;
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& f = result.samples[i].fitted;
    for (size_t p = 0; p < size_t{f.width} * f.height; ++p)
      if (f.pixels[p * 4 + 3] > 0)
        for (int c = 0; c < 3; ++c) all.push_back(std::abs(f.pixels[p * 4 + c] - samples[i].painting.pixels[p * 4 + c]));
  }
  if (all.empty()) return;
  std::nth_element(all.begin(), all.begin() + static_cast<long>(all.size() / 2), all.end());
  result.noise = 1.4826 * all[all.size() / 2];
  // Four sigma of the noise, and never below a tenth of the range: smaller errors are shading
  // a map missed, not a shape the parametrizations cannot draw.
  result.threshold = std::max(0.1, 4 * result.noise);
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& f = result.samples[i].fitted;
    const auto& paint = samples[i].painting;
    const int w = static_cast<int>(f.width), h = static_cast<int>(f.height);
    std::vector<float> err(size_t(w) * h, 0.0f);
    std::vector<uint8_t> bad(size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t p = size_t(y) * w + x;
        if (f.pixels[p * 4 + 3] <= 0) continue;
        float e = 0;
        for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(f.pixels[p * 4 + c] - paint.pixels[p * 4 + c]));
        err[p] = e;
        bad[p] = e > result.threshold;
      }
    // Erosion by a 3x3 square: band edges one or two pixels off and blurred outlines vanish, a
    // region does not.
    std::vector<uint8_t> core(bad.size(), 0);
    for (int y = 1; y + 1 < h; ++y)
      for (int x = 1; x + 1 < w; ++x) {
        bool all_bad = true;
        for (int dy = -1; dy <= 1 && all_bad; ++dy)
          for (int dx = -1; dx <= 1 && all_bad; ++dx) all_bad = bad[size_t(y + dy) * w + x + dx];
        core[size_t(y) * w + x] = all_bad;
      }
    const size_t min_pixels = std::max<size_t>(30, result.samples[i].painted / 100);
    std::vector<int> stack;
    for (int start = 0; start < w * h; ++start) {
      if (!core[start]) continue;
      ResidualFlag flag;
      flag.sample = i;
      flag.x0 = w, flag.y0 = h;
      double sum = 0;
      stack.push_back(start);
      core[start] = 0;
      while (!stack.empty()) {
        const int p = stack.back();
        stack.pop_back();
        const int x = p % w, y = p / w;
        flag.x0 = std::min<uint32_t>(flag.x0, x), flag.x1 = std::max<uint32_t>(flag.x1, x);
        flag.y0 = std::min<uint32_t>(flag.y0, y), flag.y1 = std::max<uint32_t>(flag.y1, y);
        ++flag.pixels;
        sum += err[p];
        const int next[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& d : next) {
          const int nx = x + d[0], ny = y + d[1];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int q = ny * w + nx;
          if (core[q]) {
            core[q] = 0;
            stack.push_back(q);
          }
        }
      }
      flag.mean_error = sum / static_cast<double>(flag.pixels);
      if (flag.pixels >= min_pixels) result.flags.push_back(flag);
    }
  }
}

}  // namespace stylfit
