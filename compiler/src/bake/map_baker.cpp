#include "bake/map_baker.h"

#include <algorithm>
#include <cmath>

#include "image/image_file.h"
#include "stylc/diagnostics.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

Color lerp(const Color& a, const Color& b, double t) {
  Color c;
  for (int i = 0; i < 4; ++i) c[i] = a[i] + (b[i] - a[i]) * t;
  return c;
}

double param_of(int i, int n) { return n > 1 ? static_cast<double>(i) / (n - 1) : 0.0; }

void paint_flat(std::vector<Color>& t, const PaintOp& op) {
  const int n = static_cast<int>(t.size());
  for (int i = 0; i < n; ++i) {
    double x = param_of(i, n);
    if (x >= op.from_param && x <= op.to_param) t[i] = op.value;
  }
}

void paint_gradient(std::vector<Color>& t, const PaintOp& op) {
  const int n = static_cast<int>(t.size());
  const double width = op.to_param - op.from_param;
  for (int i = 0; i < n; ++i) {
    double x = param_of(i, n);
    if (x < op.from_param || x > op.to_param) continue;
    t[i] = lerp(op.from, op.to, width > 0 ? (x - op.from_param) / width : 0.0);
  }
}

// A Gaussian of sigma (parameter units) over the whole map, written only inside the range, so
// texels just outside the range still feed the blur (as a brush blurring a selection does).
void paint_blur(std::vector<Color>& t, const PaintOp& op) {
  const int n = static_cast<int>(t.size());
  const double sigma_texels = op.sigma * (n - 1);
  const int radius = std::min(n, static_cast<int>(std::ceil(4 * sigma_texels)));
  const std::vector<Color> src = t;
  std::vector<double> weight(radius + 1);
  for (int k = 0; k <= radius; ++k)
    weight[k] = sigma_texels > 0 ? std::exp(-0.5 * (k / sigma_texels) * (k / sigma_texels)) : (k == 0 ? 1 : 0);
  for (int i = 0; i < n; ++i) {
    double x = param_of(i, n);
    if (x < op.from_param || x > op.to_param) continue;
    Color sum{0, 0, 0, 0};
    double wsum = 0;
    for (int j = std::max(0, i - radius); j <= std::min(n - 1, i + radius); ++j) {
      double w = weight[std::abs(j - i)];
      for (int c = 0; c < 4; ++c) sum[c] += w * src[j][c];
      wsum += w;
    }
    for (int c = 0; c < 4; ++c) t[i][c] = sum[c] / wsum;
  }
}

double blur_work(const PaintOp& op, int n) {
  const double radius = std::min<double>(n, std::ceil(4 * op.sigma * (n - 1)));
  return (op.to_param - op.from_param) * n * (2 * radius + 1);
}

}  // namespace

Color evaluate_stops(const std::vector<MapStop>& stops, Interpolation interp, double x) {
  if (stops.empty()) return Color{0, 0, 0, 1};
  // The last stop at or below x: two stops at one position make a right-continuous hard step.
  size_t k = stops.size();
  for (size_t i = 0; i < stops.size(); ++i)
    if (stops[i].position <= x) k = i;
  if (k == stops.size()) return stops.front().value;
  if (k + 1 == stops.size() || interp == Interpolation::Constant) return stops[k].value;
  const MapStop& a = stops[k];
  const MapStop& b = stops[k + 1];
  double t = (x - a.position) / (b.position - a.position);  // b.position > x >= a.position
  if (interp == Interpolation::Smooth) t = t * t * (3 - 2 * t);
  return lerp(a.value, b.value, t);
}

std::optional<BakedMap> bake_map(const Map& map, Diagnostics& diags) {
  BakedMap out;
  out.kind = map.kind;
  // Nearest lookups keep the bands of a stepped map crisp; once a blur or a gradient made it
  // smooth, nearest would only add a staircase, so those interpolate.
  bool stepped = map.interpolation == Interpolation::Constant;
  for (const PaintOp& op : map.paint)
    if (op.tool != PaintOp::Tool::Flat) stepped = false;
  out.filter = stepped ? MapFilter::Nearest : MapFilter::Linear;
  const int n = map.resolution;
  out.texels.resize(n);
  if (!map.image.empty()) {
    std::string error;
    auto row = read_image_row(map.image_path, map.row, error);
    if (!row) {
      diags.error(map.image_span, "cannot read image '" + map.image + "' for map '" + map.name + "': " + error);
      return std::nullopt;
    }
    // Pixel j of the row sits at parameter j / (W - 1), like a texel; resampled linearly.
    for (int i = 0; i < n; ++i) out.texels[i] = lookup(*row, out.filter, param_of(i, n));
  } else {
    const Interpolation interpolation = mutant("bake-ignores-constant") ? Interpolation::Linear : map.interpolation;
    for (int i = 0; i < n; ++i)
      out.texels[i] = evaluate_stops(map.stops, interpolation, param_of(mutant("bake-shifts-texels") ? i - 1 : i, n));
  }
  double work = 0;
  for (const PaintOp& op : map.paint)
    if (op.tool == PaintOp::Tool::Blur) work += blur_work(op, n);
  if (work > kMaxBlurWork) {
    auto& d = diags.error(map.span, "blurring map '" + map.name + "' at resolution " + std::to_string(n) +
                                        " is too expensive");
    Diagnostics::note(d, map.span, "lower the map's resolution or the blur sigma");
    return std::nullopt;
  }
  for (const PaintOp& op : map.paint) {
    switch (op.tool) {
      case PaintOp::Tool::Flat: paint_flat(out.texels, op); break;
      case PaintOp::Tool::Gradient: paint_gradient(out.texels, op); break;
      case PaintOp::Tool::Blur: paint_blur(out.texels, op); break;
    }
  }
  if (out.kind == MapKind::Value)
    for (Color& c : out.texels) c = Color{c[0], c[0], c[0], 1};
  return out;
}

Color lookup(const std::vector<Color>& texels, MapFilter filter, double x) {
  const int n = static_cast<int>(texels.size());
  if (n == 0) return Color{0, 0, 0, 1};
  if (!(x >= 0)) x = 0;  // also catches NaN, as the shader's clamp-then-index does
  if (x > 1) x = 1;
  const double t = x * (n - 1);
  if (filter == MapFilter::Nearest) return texels[std::clamp(static_cast<int>(std::floor(t + 0.5)), 0, n - 1)];
  const double f = std::floor(t);
  const int a = std::clamp(static_cast<int>(f), 0, n - 1);
  const int b = std::min(a + 1, n - 1);
  return lerp(texels[a], texels[b], t - f);
}

bool is_identity_map(const Map& map) {
  if (map.kind != MapKind::Value || !map.image.empty() || !map.paint.empty()) return false;
  if (map.interpolation != Interpolation::Linear || map.stops.size() < 2) return false;
  if (map.stops.front().position != 0 || map.stops.back().position != 1) return false;
  for (const MapStop& s : map.stops)
    if (std::abs(s.value[0] - s.position) > 1e-12 && !mutant("identity-map-ignores-values")) return false;
  for (size_t i = 1; i < map.stops.size(); ++i)
    if (map.stops[i].position == map.stops[i - 1].position) return false;
  return true;
}

}  // namespace stylc
