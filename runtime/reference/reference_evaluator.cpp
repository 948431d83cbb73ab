#include "reference_evaluator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "stylc/maps.h"
#include "stylc/lic.h"
#include "stylc/noise.h"
#include "stylc/pass_layout.h"
#include "shadow_twin.h"

namespace stylrun {
namespace {

using stylc::ir::Op;
using Vec3 = std::array<double, 3>;
using Rgba = std::array<double, 4>;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Zero, denormal-length and NaN vectors take the fallback (the format's "safe normalize").
Vec3 normalized(const Vec3& v, const Vec3& fallback) {
  const double len2 = dot(v, v);
  if (!(len2 > 1e-20)) return fallback;
  const double inv = 1 / std::sqrt(len2);
  return {v[0] * inv, v[1] * inv, v[2] * inv};
}

double angle(double cosine) { return std::acos(std::clamp(cosine, -1.0, 1.0)); }

constexpr double kPi = std::numbers::pi;

// A closed interval of values a GPU's result may take.
struct Bounds {
  double lo = 0, hi = 0;
};
// Per channel bounds of an RGBA colour.
struct ColorBounds {
  Rgba lo{}, hi{};
};

Bounds product(const Bounds& a, const Bounds& b) {
  const double p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(std::begin(p), std::end(p)), *std::max_element(std::begin(p), std::end(p))};
}

// The range of a lookup over parameters [a, b]: its ends and every texel a lookup between them
// can reach (linear: the texel centres inside, where the piecewise-linear curve bends; nearest:
// the texels whose cells meet it).
ColorBounds lookup_range(const std::vector<stylc::Color>& texels, stylc::MapFilter filter, double a, double b) {
  const stylc::Color ea = stylc::lookup(texels, filter, a), eb = stylc::lookup(texels, filter, b);
  ColorBounds r;
  for (int c = 0; c < 4; ++c) r.lo[c] = std::min(ea[c], eb[c]), r.hi[c] = std::max(ea[c], eb[c]);
  const int n = static_cast<int>(texels.size());
  if (n < 2 || !(a < b)) return r;  // NaN: the lookup takes texel 0, as the ends did
  const double ta = std::clamp(a, 0.0, 1.0) * (n - 1), tb = std::clamp(b, 0.0, 1.0) * (n - 1);
  const bool nearest = filter == stylc::MapFilter::Nearest;
  const int first = std::clamp(static_cast<int>(nearest ? std::floor(ta + 0.5) : std::ceil(ta)), 0, n - 1);
  const int last = std::clamp(static_cast<int>(nearest ? std::floor(tb + 0.5) : std::floor(tb)), 0, n - 1);
  for (int i = first; i <= last; ++i)
    for (int c = 0; c < 4; ++c) r.lo[c] = std::min(r.lo[c], texels[i][c]), r.hi[c] = std::max(r.hi[c], texels[i][c]);
  return r;
}
constexpr double kDepthJump = 0.05;  // relative depth difference that counts as a discontinuity

class PixelEvaluator {
 public:
  PixelEvaluator(const stylc::CompileResult& c, const GBufferImages& g, const UniformValues& u, const ReferenceOptions& o)
      : c_(c), g_(g), u_(u), o_(o), values_(c.module.nodes.size()) {
    if (c.atlas) {
      for (size_t r = 0; r < c.atlas->rows.size(); ++r) {
        const int map = c.atlas->rows[r].map;
        if (rows_.size() <= static_cast<size_t>(map)) rows_.resize(map + 1);
        rows_[map] = {c.atlas->texels(static_cast<int>(r)), c.atlas->rows[r].filter};
      }
    }
  }

  // Returns false for a pixel the style pass does not draw: outside the region, or not covered
  // and (in the style pass, after the screen passes) not within the widest extend.
  bool run(int x, int y) {
    site_ = {};
    site_.x = x;
    site_.y = y;
    if (distance_ && style_pass_) site_ = distance_site(*distance_, g_, x, y);
    if (!in_region(o_.region, x, y) || !g_.covered(site_.x, site_.y)) return false;
    fx_ = x;
    fy_ = y;
    x_ = site_.x;
    y_ = site_.y;
    const size_t p = g_.pixel(x_, y_);
    n_ = normalized({g_.normal[p * 4], g_.normal[p * 4 + 1], g_.normal[p * 4 + 2]}, {0, 0, 1});
    depth_ = g_.depth.empty() ? 0 : g_.depth[p];
    for (size_t i = 0; i < values_.size(); ++i) values_[i] = node(c_.module.nodes[i]);
    if (bounded()) {
      bounds_.resize(values_.size());
      for (size_t i = 0; i < values_.size(); ++i) bounds_[i] = node_bounds(c_.module.nodes[i], values_[i]);
    }
    return true;
  }

  double value(stylc::ir::NodeId id) const { return values_[id]; }
  bool bounded() const { return o_.map_allowance > 0; }
  Bounds bounds(stylc::ir::NodeId id) const { return bounds_[id]; }

  ColorBounds layer_color_bounds(const stylc::ir::Layer& l) const {
    const Bounds v = bounds_[l.behavior];
    ColorBounds c = l.color_map >= 0 ? lookup_bounds(l.color_map, v) : ColorBounds{{v.lo, v.lo, v.lo, 1}, {v.hi, v.hi, v.hi, 1}};
    c.lo[3] *= layer_opacity(l);
    c.hi[3] *= layer_opacity(l);
    return c;
  }

  // The distance passes' floods, computed before the pixels that read them; from then on run()
  // is the style pass's (the LIC pre-pass does not extend beyond the silhouette).
  void set_distance(DistanceFloods f) { distance_ = std::move(f); }
  void begin_style_pass() { style_pass_ = true; }
  const ReferenceOptions& options() const { return o_; }

  // LIC results by Lic node, computed before the pixels that read them.
  void set_lic(stylc::ir::NodeId node, std::vector<float> image) { lic_[node] = std::move(image); }

  double noise_at(int noise) const {
    const size_t q = g_.pixel(x_, y_) * 4;
    const stylc::NoiseParams p = stylc::noise_params(c_.style.noises[noise], c_.style.quality);
    const bool drop = c_.style.quality.noise_subpixel == stylc::Quality::NoiseSubpixel::Drop &&
                      p.type == stylc::NoiseParams::Type::Gradient && p.octaves > 1;
    // Object space: (p - centre) / radius in float, as the shader's noise_p (u.object).
    const stylc::Noise& nz = c_.style.noises[noise];
    if (nz.space == stylc::Noise::Space::Screen) {
      // As the shader's noise_p and noise_h (templates/lib/noise_zoom.glsl), in float.
      const std::array<float, 4>& o = u_.object;
      const float h = stylc::noise_detail::zoom_view_height(static_cast<float>(depth_), u_.view[1], u_.view[2], o[3]);
      return stylc::evaluate_zoom_noise(p, (g_.position[q] - o[0]) * o[3], (g_.position[q + 1] - o[1]) * o[3],
                                        (g_.position[q + 2] - o[2]) * o[3], h);
    }
    const bool object = nz.space == stylc::Noise::Space::Object;
    const std::array<float, 4> o = object ? u_.object : std::array<float, 4>{0, 0, 0, 1};
    const float x = object ? (g_.position[q] - o[0]) * o[3] : g_.position[q];
    const float y = object ? (g_.position[q + 1] - o[1]) * o[3] : g_.position[q + 1];
    const float z = object ? (g_.position[q + 2] - o[2]) * o[3] : g_.position[q + 2];
    return stylc::evaluate_noise(p, x, y, z, drop ? (object ? footprint() * o[3] : footprint()) : 0.0f);
  }

  // The model-space size of the pixel for quality.noise_subpixel: drop, as
  // templates/lib/noise_footprint.glsl computes it (in float, like the GPU).
  float footprint() const {
    const size_t c = g_.pixel(x_, y_) * 4;
    auto axis = [&](int dx, int dy) {
      float best = -1;
      for (int s = -1; s <= 1; s += 2) {
        const int x = x_ + s * dx, y = y_ + s * dy;
        if (x < 0 || y < 0 || x >= g_.width || y >= g_.height || !(g_.position[g_.pixel(x, y) * 4 + 3] > 0.5f)) continue;
        const size_t q = g_.pixel(x, y) * 4;
        float d2 = 0;
        for (int i = 0; i < 3; ++i) d2 += (g_.position[q + i] - g_.position[c + i]) * (g_.position[q + i] - g_.position[c + i]);
        const float dist = std::sqrt(d2);
        best = best < 0 ? dist : std::min(best, dist);
      }
      return std::max(best, 0.0f);
    };
    return std::max(axis(1, 0), axis(0, 1));
  }

  Rgba layer_color(const stylc::ir::Layer& l) {
    const double v = values_[l.behavior];
    Rgba c = l.color_map >= 0 ? lookup(l.color_map, v) : Rgba{v, v, v, 1};
    c[3] *= layer_opacity(l);
    return c;
  }

  // The GLSL writer's opacity(): with a layer extending in the style, a layer is drawn beyond
  // the silhouette only within its own extend (in float, as there).
  double layer_opacity(const stylc::ir::Layer& l) const {
    if (!distance_ || !(distance_->widest_extend > 0)) return l.opacity;
    const bool drawn = l.extend > 0 ? site_.outside_d <= static_cast<float>(l.extend) : site_.outside_d == 0.0f;
    return drawn ? l.opacity : 0.0;
  }

 private:
  ColorBounds lookup_bounds(int map, const Bounds& x) const {
    const auto& [texels, filter] = rows_.at(map);
    return lookup_range(texels, filter, x.lo - o_.map_allowance, x.hi + o_.map_allowance);
  }

  // The bounds of node n, whose nominal value is `value`: what GPU arithmetic within the
  // allowance at every lookup can make of it. Leaves are nominal; the allowance enters at the
  // lookups, and every other operation is monotone in each argument on [0, 1].
  Bounds node_bounds(const stylc::ir::Node& n, double value) const {
    auto arg = [&](size_t i) { return bounds_[n.args[i]]; };
    switch (n.op) {
      case Op::Multiply: {
        Bounds p{1, 1};
        for (size_t i = 0; i < n.args.size(); ++i) p = product(p, arg(i));
        return p;
      }
      case Op::Screen: {
        Bounds q{1, 1};
        for (size_t i = 0; i < n.args.size(); ++i) q = product(q, {1 - arg(i).hi, 1 - arg(i).lo});
        return {1 - q.hi, 1 - q.lo};
      }
      case Op::Invert: return {1 - arg(0).hi, 1 - arg(0).lo};
      case Op::Map: {
        const ColorBounds c = lookup_bounds(n.ref, arg(0));
        return {c.lo[0], c.hi[0]};
      }
      case Op::Offset: {
        const double a = n.value * (arg(1).lo - 0.5), b = n.value * (arg(1).hi - 0.5);
        return {std::clamp(arg(0).lo + std::min(a, b), 0.0, 1.0), std::clamp(arg(0).hi + std::max(a, b), 0.0, 1.0)};
      }
      // Leaves: nominal. Listed one by one so that a new operation is a build error here
      // (-Werror=switch), not silently nominal.
      case Op::Const:
      case Op::Diffuse:
      case Op::Specular:
      case Op::Silhouette:
      case Op::Curvature:
      case Op::Thickness:
      case Op::Noise:
      case Op::Lic:
      case Op::Contour:
      case Op::Outside:
      case Op::Sculpt: return {value, value};
      case Op::Shadow: {
        const ShadowValue v = shadow_at(n.ref);
        return {v.lo, v.hi};
      }
    }
    throw std::logic_error("the CPU reference has no bounds for operation " + std::to_string(static_cast<int>(n.op)));
  }

  Rgba lookup(int map, double x) {
    const auto& [texels, filter] = rows_.at(map);
    return stylc::lookup(texels, filter, x + o_.map_bias);
  }

  ShadowValue shadow_at(int light_index) const {
    for (const ShadowMapImage& map : g_.shadows)
      if (map.light == light_index)
        return shadow_value(map, u_.shadow_matrices.at(light_index), &g_.position[g_.pixel(x_, y_) * 4], n_, light(light_index),
                            c_.style.quality);
    throw std::logic_error("the CPU reference has no shadow map for light " + std::to_string(light_index));
  }

  Vec3 light(int index) const {
    const auto& l = u_.lights.at(index);
    return {l[0], l[1], l[2]};
  }

  Vec3 view_vector() const {
    if (u_.view[2] > 0.5f) return {0, 0, 1};
    const double ndc_x = (x_ + 0.5) / g_.width * 2 - 1;
    const double ndc_y = 1 - (y_ + 0.5) / g_.height * 2;
    const Vec3 p{ndc_x * u_.view[0] * depth_, ndc_y * u_.view[1] * depth_, -depth_};
    return normalized({-p[0], -p[1], -p[2]}, {0, 0, 1});
  }

  // A neighbour `dx, dy` away counts when it is in the image, covered and on the same surface;
  // `n` is its normal, normalized toward the centre's.
  bool neighbour(int dx, int dy, Vec3& n) const {
    const int x = x_ + dx, y = y_ + dy;
    if (x < 0 || y < 0 || x >= g_.width || y >= g_.height || !g_.covered(x, y)) return false;
    const size_t q = g_.pixel(x, y);
    if (!(std::abs(g_.depth[q] - depth_) <= kDepthJump * depth_)) return false;
    n = normalized({g_.normal[q * 4], g_.normal[q * 4 + 1], g_.normal[q * 4 + 2]}, n_);
    return true;
  }

  // Central where both sides are usable, one-sided where one is, per `width` pixels.
  static double difference(double a, bool ua, double b, bool ub, double c) {
    if (ua && ub) return 0.5 * (a - b);
    if (ua) return a - c;
    if (ub) return c - b;
    return 0;
  }

  // d n.x / dx and d n.y / dy per `width` pixels with quality.curvature_stencil; +y is the row
  // above (templates/lib/curvature_cross.glsl and curvature_box.glsl).
  std::array<double, 2> normal_derivatives() const {
    const stylc::Quality& q = c_.style.quality;
    const int w = q.curvature_width;
    Vec3 e{}, west{}, north{}, south{};
    const bool ue = neighbour(w, 0, e), uw = neighbour(-w, 0, west);
    const bool un = neighbour(0, -w, north), us = neighbour(0, w, south);
    double dx = difference(e[0], ue, west[0], uw, n_[0]);
    double dy = difference(north[1], un, south[1], us, n_[1]);
    if (q.curvature_stencil == stylc::Quality::CurvatureStencil::Cross) return {dx, dy};
    Vec3 ne{}, nw{}, se{}, sw{};
    const bool une = neighbour(w, -w, ne), unw = neighbour(-w, -w, nw);
    const bool use = neighbour(w, w, se), usw = neighbour(-w, w, sw);
    double wx = 2, wy = 2;
    dx *= 2;
    dy *= 2;
    if (une && unw) dx += 0.5 * (ne[0] - nw[0]), wx += 1;
    if (use && usw) dx += 0.5 * (se[0] - sw[0]), wx += 1;
    if (une && use) dy += 0.5 * (ne[1] - se[1]), wy += 1;
    if (unw && usw) dy += 0.5 * (nw[1] - sw[1]), wy += 1;
    return {dx / wx, dy / wy};
  }

  // The unit normal the shader derives at fragment (x, y), (0, 0, 1) where nothing is drawn;
  // beyond the silhouette, its nearest contour pixel's.
  Vec3 normal_at(int x, int y) const {
    if (x < 0 || y < 0 || x >= g_.width || y >= g_.height) return {0, 0, 1};
    if (distance_ && style_pass_) {
      const DistanceSite s = distance_site(*distance_, g_, x, y);
      x = s.x;
      y = s.y;
    }
    const size_t q = g_.pixel(x, y) * 4;
    return normalized({g_.normal[q], g_.normal[q + 1], g_.normal[q + 2]}, {0, 0, 1});
  }

  double curvature() const {
    // Mean curvature of the screen-space normal field, per unit of image height. The mapping is
    // always the exact one: quality.curvature_mapping: rational is an approximation of it.
    using Estimator = stylc::Quality::CurvatureEstimator;
    double kappa = 0;
    switch (c_.style.quality.curvature_estimator) {
      case Estimator::Stencil: {
        const auto [dx, dy] = normal_derivatives();
        kappa = 0.5 * (dx + dy) / c_.style.quality.curvature_width * g_.height;
        break;
      }
      case Estimator::Derivatives: {
        // templates/lib/curvature_quad.glsl: dFdx and dFdy within the 2x2 quad (pixels 2i and
        // 2i + 1) of the fragment, fine: each pixel's own row and column. +y is the row above.
        const int x0 = fx_ & ~1, y0 = fy_ & ~1;
        const double dx = normal_at(x0 + 1, fy_)[0] - normal_at(x0, fy_)[0];
        const double dy = -(normal_at(fx_, y0 + 1)[1] - normal_at(fx_, y0)[1]);
        kappa = 0.5 * (dx + dy) * g_.height;
        break;
      }
      case Estimator::Mesh: {
        // templates/lib/curvature_mesh.glsl: the mesh's curvature times the image height in
        // model units at this depth.
        const double h = g_.mean_curvature[g_.pixel(x_, y_)];
        kappa = h * 2.0 * u_.view[1] * (u_.view[2] > 0.5f ? 1.0 : depth_);
        break;
      }
    }
    return 0.5 * (1 + std::tanh(u_.params[stylc::param_index("curvature_scale")] * kappa));
  }

  double thickness() const {
    const double back = g_.back_depth[g_.pixel(x_, y_)];
    if (!(back > 0)) return 0;
    const double t = std::abs(depth_ - back) / std::max<double>(u_.params[stylc::param_index("thickness_range")], 1e-6);
    return t >= 0 ? std::min(t, 1.0) : 0.0;  // NaN depth: thin, as the GLSL says
  }

  double node(const stylc::ir::Node& n) {
    auto arg = [&](size_t i) { return values_[n.args[i]]; };
    switch (n.op) {
      case Op::Const: return n.value;
      case Op::Diffuse: return 1 - angle(dot(n_, light(n.ref))) / kPi;
      case Op::Specular: {
        const Vec3 l = light(n.ref), v = view_vector();
        const Vec3 h = normalized({l[0] + v[0], l[1] + v[1], l[2] + v[2]}, {0, 0, 0});
        return 1 - angle(dot(n_, h)) / kPi;
      }
      case Op::Silhouette: return 1 - 2 * angle(std::max(dot(n_, view_vector()), 0.0)) / kPi;
      case Op::Curvature: return curvature();
      case Op::Thickness: return thickness();
      // The model-space position as the G-buffer holds it (float), the same input the GPU has.
      case Op::Noise: return noise_at(n.ref);
      // templates/lib/contour.glsl's functions on the distances the flood gives, in float as there.
      case Op::Contour: return stylc::contour_value(site_.contour_d, u_.params[stylc::param_index("contour_width")]);
      case Op::Outside: return stylc::outside_value(site_.outside_d, static_cast<float>(n.value));
      case Op::Sculpt:
        return stylc::sculpt_value(site_.contour_d, site_.centre_d, static_cast<float>(c_.module.passes.distance.settings.reach));
      case Op::Shadow: return shadow_at(n.ref).value;
      case Op::Lic: {
        auto it = lic_.find(static_cast<stylc::ir::NodeId>(&n - c_.module.nodes.data()));
        return it == lic_.end() ? 0.0 : it->second[g_.pixel(x_, y_)];
      }
      case Op::Multiply: {
        double p = 1;
        for (size_t i = 0; i < n.args.size(); ++i) p *= arg(i);
        return p;
      }
      case Op::Screen: {
        double q = 1;
        for (size_t i = 0; i < n.args.size(); ++i) q *= 1 - arg(i);
        return 1 - q;
      }
      case Op::Invert: return 1 - arg(0);
      case Op::Map: return lookup(n.ref, arg(0))[0];
      case Op::Offset: return std::clamp(arg(0) + n.value * (arg(1) - 0.5), 0.0, 1.0);
    }
    // Unreachable while every case is above (-Werror=switch): never a silent 0.
    throw std::logic_error("the CPU reference has no formula for operation " + std::to_string(static_cast<int>(n.op)));
  }

  const stylc::CompileResult& c_;
  const GBufferImages& g_;
  const UniformValues& u_;
  const ReferenceOptions& o_;
  std::vector<double> values_;
  std::vector<Bounds> bounds_;  // with map_allowance
  std::vector<std::pair<std::vector<stylc::Color>, stylc::MapFilter>> rows_;  // by Style::maps index
  std::map<stylc::ir::NodeId, std::vector<float>> lic_;
  std::optional<DistanceFloods> distance_;
  bool style_pass_ = false;
  DistanceSite site_;
  int fx_ = 0, fy_ = 0;  // the fragment
  int x_ = 0, y_ = 0;    // where its G-buffer is read: the fragment, or its nearest contour pixel
  Vec3 n_{0, 0, 1};
  double depth_ = 0;
};

double blend(stylc::BlendMode mode, double cb, double cs) {
  switch (mode) {
    case stylc::BlendMode::Normal: return cs;
    case stylc::BlendMode::Multiply: return cb * cs;
    case stylc::BlendMode::Screen: return cb + cs - cb * cs;
    case stylc::BlendMode::Overlay: return cb <= 0.5 ? cs * 2 * cb : cs + (2 * cb - 1) - cs * (2 * cb - 1);
    case stylc::BlendMode::Add: return std::min(cb + cs, 1.0);
  }
  return cs;
}

// W3C Compositing Level 1 source-over with a separable blend mode, on straight colours.
void composite(Rgba& backdrop, const Rgba& source, stylc::BlendMode mode) {
  const double ab = backdrop[3], as = std::clamp(source[3], 0.0, 1.0);
  const double ao = as + ab * (1 - as);
  Rgba out{0, 0, 0, ao};
  for (int c = 0; c < 3; ++c) {
    const double cs = (1 - ab) * source[c] + ab * blend(mode, backdrop[c], source[c]);
    const double co = as * cs + ab * backdrop[c] * (1 - as);  // premultiplied
    out[c] = ao > 0 ? std::clamp(co / ao, 0.0, 1.0) : 0;
  }
  backdrop = out;
}

// composite() over boxes of colours and alphas. For fixed alphas every channel of the result
// is non-decreasing in the source's and the backdrop's (each blend mode is, on [0, 1]), and for
// fixed colours it is linear-fractional in each alpha, so its extremes lie at the corners of the
// alpha box: the lowest colours at each corner give the low bound, the highest the high one.
void composite_bounds(ColorBounds& backdrop, const ColorBounds& source, stylc::BlendMode mode) {
  ColorBounds out;
  out.lo.fill(1);
  out.hi.fill(0);
  for (double ab : {backdrop.lo[3], backdrop.hi[3]})
    for (double as : {source.lo[3], source.hi[3]}) {
      Rgba low{backdrop.lo[0], backdrop.lo[1], backdrop.lo[2], ab}, high{backdrop.hi[0], backdrop.hi[1], backdrop.hi[2], ab};
      composite(low, {source.lo[0], source.lo[1], source.lo[2], as}, mode);
      composite(high, {source.hi[0], source.hi[1], source.hi[2], as}, mode);
      for (int c = 0; c < 4; ++c) {
        out.lo[c] = std::min({out.lo[c], low[c], high[c]});
        out.hi[c] = std::max({out.hi[c], low[c], high[c]});
      }
    }
  backdrop = out;
}

// The layers composited at the pixel `eval` ran last, each one's behavior given to `behavior`.
template <class Behavior>
Rgba stack_layers(const stylc::CompileResult& c, PixelEvaluator& eval, Behavior behavior) {
  Rgba stack{0, 0, 0, 0};
  for (size_t i = 0; i < c.module.layers.size(); ++i) {
    const stylc::ir::Layer& l = c.module.layers[i];
    behavior(i, eval.value(l.behavior));
    // On transparent black every mode is source-over; the first layer's mode cannot matter.
    composite(stack, eval.layer_color(l), i == 0 ? stylc::BlendMode::Normal : l.blend);
  }
  return stack;
}

}  // namespace

// LIC's twin: the LIC passes, as the GPU runs them: the pre-pass's scalars (stored as float, as the
// RGBA32F attachments hold them, 0 where uncovered), then each LIC over those images.
void compute_lic(const stylc::CompileResult& c, const GBufferImages& g, PixelEvaluator& eval) {
  const stylc::PassLayout& layout = c.module.passes;
  if (!layout.has_lic()) return;
  const size_t pixels = static_cast<size_t>(g.width) * g.height;
  std::vector<std::vector<float>> channels(layout.channels.size(), std::vector<float>(pixels, 0.0f));
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (!eval.run(x, y)) continue;  // Lic nodes read 0 here; no guide depends on one
      for (size_t k = 0; k < layout.channels.size(); ++k) {
        const stylc::PrepassChannel& ch = layout.channels[k];
        // The surface key is not read here: the LIC below tests coverage and depth themselves.
        if (ch.kind == stylc::PrepassChannel::Kind::Surface) continue;
        channels[k][g.pixel(x, y)] = static_cast<float>(ch.kind == stylc::PrepassChannel::Kind::Noise ? eval.noise_at(ch.noise)
                                                                                                     : eval.value(ch.node));
      }
    }
  std::vector<float> coverage(pixels);
  for (size_t p = 0; p < pixels; ++p) coverage[p] = g.normal[p * 4 + 3];
  for (const stylc::LicPass& l : layout.lics) {
    const stylc::Lic& lic = *c.style.noises[l.noise].lic;
    stylc::LicImages img;
    img.width = g.width;
    img.height = g.height;
    img.noise = channels[l.noise_channel].data();
    img.guide = l.guide_channel >= 0 ? channels[l.guide_channel].data() : nullptr;
    img.coverage = coverage.data();
    img.depth = g.depth.data();
    img.tangent = g.tangent.empty() ? nullptr : g.tangent.data();
    stylc::LicParams params;
    params.tangent_field = lic.field == stylc::Lic::Field::Tangent;
    params.rotate90 = lic.rotate == 90;
    // As lic_pass.glsl computes it, in float.
    params.half_length = static_cast<float>(lic.length) * static_cast<float>(g.height) / 1080.0f;
    params.steps = stylc::lic_steps(lic, c.style.quality);
    params.field_stride = c.style.quality.lic_field == stylc::Quality::LicField::Half ? 2 : 1;
    params.output_stride = c.style.quality.lic_resolution == stylc::Quality::LicResolution::Half ? 2 : 1;
    eval.set_lic(l.node, stylc::lic_image(img, params));
  }
}

namespace {

// The CPU twin of each screen pass kind (stylc/pass_layout.h's screen_pass_kind_names()): its
// images, as the GPU computes them, before the pixels that read them.
struct ScreenPassTwin {
  const char* kind;
  void (*compute)(const stylc::CompileResult& c, const GBufferImages& g, PixelEvaluator& eval);
};
void compute_distance(const stylc::CompileResult& c, const GBufferImages& g, PixelEvaluator& eval) {
  if (c.module.passes.distance.contour) eval.set_distance(compute_distance_floods(c, g, eval.options().region));
}
constexpr ScreenPassTwin kScreenPassTwins[] = {{"lic", compute_lic}, {"distance", compute_distance}};

void compute_screen_passes(const stylc::CompileResult& c, const GBufferImages& g, PixelEvaluator& eval) {
  for (const std::string& kind : stylc::screen_pass_kind_names()) {
    const auto twin = std::find_if(std::begin(kScreenPassTwins), std::end(kScreenPassTwins),
                                   [&](const ScreenPassTwin& t) { return kind == t.kind; });
    // A kind the compiler has and the reference lacks is a stylrun bug, never a silent 0.
    if (twin == std::end(kScreenPassTwins)) throw std::logic_error("the CPU reference has no twin of screen pass kind '" + kind + "'");
    twin->compute(c, g, eval);
  }
  eval.begin_style_pass();
}

}  // namespace

bool has_screen_pass_twin(const std::string& kind) {
  for (const ScreenPassTwin& t : kScreenPassTwins)
    if (kind == t.kind) return true;
  return false;
}

ReferenceImage evaluate_reference(const stylc::CompileResult& c, const GBufferImages& g, const UniformValues& u,
                                  const ReferenceOptions& options, bool keep_nodes) {
  ReferenceImage out;
  out.width = g.width;
  out.height = g.height;
  const size_t pixels = static_cast<size_t>(g.width) * g.height;
  out.color.assign(pixels * 4, 0);
  out.drawn.assign(pixels, 0);
  out.behaviors.assign(c.module.layers.size(), std::vector<double>(pixels, 0));
  if (keep_nodes) out.nodes.assign(c.module.nodes.size(), std::vector<double>(pixels, 0));
  PixelEvaluator eval(c, g, u, options);
  if (eval.bounded()) {
    out.color_low = out.color_high = out.color;
    out.behaviors_low = out.behaviors_high = out.behaviors;
  }
  compute_screen_passes(c, g, eval);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (!eval.run(x, y)) continue;
      const size_t p = g.pixel(x, y);
      out.drawn[p] = 1;
      const Rgba stack = stack_layers(c, eval, [&](size_t i, double v) { out.behaviors[i][p] = v; });
      for (int ch = 0; ch < 4; ++ch) out.color[p * 4 + ch] = stack[ch];
      if (eval.bounded()) {
        ColorBounds box;  // transparent black, exactly
        for (size_t i = 0; i < c.module.layers.size(); ++i) {
          const stylc::ir::Layer& l = c.module.layers[i];
          out.behaviors_low[i][p] = eval.bounds(l.behavior).lo;
          out.behaviors_high[i][p] = eval.bounds(l.behavior).hi;
          composite_bounds(box, eval.layer_color_bounds(l), i == 0 ? stylc::BlendMode::Normal : l.blend);
        }
        for (int ch = 0; ch < 4; ++ch) {
          out.color_low[p * 4 + ch] = std::min(box.lo[ch], stack[ch]);
          out.color_high[p * 4 + ch] = std::max(box.hi[ch], stack[ch]);
        }
      }
      for (size_t i = 0; keep_nodes && i < c.module.nodes.size(); ++i)
        out.nodes[i][p] = eval.value(static_cast<stylc::ir::NodeId>(i));
    }
  }
  return out;
}

ReferencePixel evaluate_reference_pixel(const stylc::CompileResult& c, const GBufferImages& g, const UniformValues& u,
                                        int x, int y, const ReferenceOptions& options) {
  ReferencePixel out;
  out.behaviors.assign(c.module.layers.size(), 0);
  out.nodes.assign(c.module.nodes.size(), 0);
  PixelEvaluator eval(c, g, u, options);
  compute_screen_passes(c, g, eval);
  if (!eval.run(x, y)) return out;
  out.covered = true;
  out.color = stack_layers(c, eval, [&](size_t i, double v) { out.behaviors[i] = v; });
  for (size_t i = 0; i < c.module.nodes.size(); ++i) out.nodes[i] = eval.value(static_cast<stylc::ir::NodeId>(i));
  return out;
}

}  // namespace stylrun
