#include "style_reference.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

namespace independent {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = 3.14159265358979323846;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 unit(const Vec3& v, const Vec3& fallback) {
  const double l = std::sqrt(dot(v, v));
  if (!(l > 0) || !std::isfinite(l)) return fallback;
  return {v[0] / l, v[1] / l, v[2] / l};
}

double acos_clamped(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

struct Parser {
  const std::string& s;
  size_t i = 0;
  std::string error;

  void skip() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool eat(char c) {
    skip();
    if (i < s.size() && s[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
  // a * b * c is multiply(a, b, c).
  std::optional<Expr> product() {
    std::vector<Expr> factors;
    do {
      auto f = primary();
      if (!f) return std::nullopt;
      factors.push_back(*f);
    } while (eat('*'));
    if (factors.size() == 1) return factors[0];
    return Expr{"multiply", 0, factors};
  }
  std::optional<Expr> primary() {
    skip();
    if (i >= s.size()) return fail("expected a behavior");
    const char c = s[i];
    if (c == '(') {
      ++i;
      auto e = product();
      if (!e || !eat(')')) return fail("expected ')'");
      return e;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-') {
      size_t used = 0;
      const double v = std::stod(s.substr(i), &used);
      i += used;
      return Expr{"", v, {}};
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' || s[j] == '-')) ++j;
      Expr e{s.substr(i, j - i), 0, {}};
      i = j;
      if (eat('(')) {
        if (!eat(')')) {
          do {
            auto a = product();
            if (!a) return std::nullopt;
            e.args.push_back(*a);
          } while (eat(','));
          if (!eat(')')) return fail("expected ')' or ','");
        }
      }
      return e;
    }
    return fail(std::string("unexpected '") + c + "'");
  }
  std::optional<Expr> fail(const std::string& why) {
    if (error.empty()) error = why + " at column " + std::to_string(i + 1);
    return std::nullopt;
  }
};

double blend(const std::string& mode, double cb, double cs) {
  if (mode == "multiply") return cb * cs;
  if (mode == "screen") return cb + cs - cb * cs;
  if (mode == "overlay") return cb <= 0.5 ? 2 * cb * cs : 1 - 2 * (1 - cb) * (1 - cs);
  if (mode == "add") return std::min(1.0, cb + cs);
  return cs;  // normal
}

// Whether `e` reads the base parametrization `name`; the names of lights, maps and noises in
// the arguments are not behaviors.
bool reads(const Expr& e, const std::string& name) {
  if (e.name == name) return true;
  if (e.name == "diffuse" || e.name == "specular" || e.name == "shadow") return false;
  const bool reference_args = e.name == "map" || e.name == "offset" || e.name == "texture";
  for (size_t i = 0; i < (reference_args ? std::min<size_t>(1, e.args.size()) : e.args.size()); ++i)
    if (reads(e.args[i], name)) return true;
  return false;
}

}  // namespace

std::optional<Expr> parse_behavior(const std::string& text, std::string& error) {
  Parser p{text, 0, ""};
  auto e = p.product();
  p.skip();
  if (e && p.i != text.size()) p.fail("unexpected text");
  error = p.error;
  return p.error.empty() ? e : std::nullopt;
}

std::optional<StyleReference> StyleReference::load(const fs::path& path, const std::array<double, 9>& view,
                                                   std::string& why, bool with_scene) {
  const YAML::Node doc = YAML::LoadFile(path.string());
  StyleReference r;
  r.view_ = view;
  for (const auto& l : doc["lights"]) {
    const YAML::Node light = l.second;
    Vec3 d;
    if (light["direction"]) {
      d = {light["direction"][0].as<double>(), light["direction"][1].as<double>(), light["direction"][2].as<double>()};
    } else {
      const double az = light["azimuth"].as<double>() * kPi / 180, el = light["elevation"].as<double>() * kPi / 180;
      d = {std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
    }
    d = unit(d, {0, 0, 1});
    const Vec3 dv{view[0] * d[0] + view[1] * d[1] + view[2] * d[2], view[3] * d[0] + view[4] * d[1] + view[5] * d[2],
                  view[6] * d[0] + view[7] * d[1] + view[8] * d[2]};
    r.lights_[l.first.as<std::string>()] = unit(dv, {0, 0, 1});
    r.world_lights_[l.first.as<std::string>()] = d;
  }
  const YAML::Node quality = doc["quality"], params = doc["params"];
  const auto knob = [&](const char* key, const std::string& fallback) {
    return quality && quality[key] ? quality[key].as<std::string>() : fallback;
  };
  for (const auto& p : params ? params : YAML::Node(YAML::NodeType::Map)) {
    const std::string name = p.first.as<std::string>();
    if (!r.params_.contains(name))
      throw std::runtime_error(path.string() + ": params." + name + ": a param the independent reference does not know");
    r.params_[name] = p.second.as<double>();
  }
  r.curvature_width_ = std::stoi(knob("curvature_width", "1"));
  if (knob("noise_subpixel", "keep") != "keep" || knob("lic_field", "full") != "full" ||
      knob("lic_resolution", "full") != "full") {
    why = "quality.noise_subpixel: drop, quality.lic_field: half or quality.lic_resolution: half";
    return std::nullopt;
  }
  const int octaves_max = std::stoi(knob("noise_octaves_max", "8"));
  const double steps_scale = std::stod(knob("lic_steps_scale", "1"));
  for (const auto& n : doc["noise"]) {
    Noise noise{parse_noise(n.second, octaves_max), std::nullopt};
    if (const YAML::Node lic = n.second["lic"]) {
      LicDef d;
      d.tangent = lic["field"] && lic["field"].as<std::string>() == "tangent";
      d.rotate90 = lic["rotate"] && lic["rotate"].as<int>() == 90;
      if (lic["length"]) d.length = lic["length"].as<double>();
      d.steps = static_cast<int>(std::lround((lic["steps"] ? lic["steps"].as<double>() : 8.0) * steps_scale));
      noise.lic = d;
    }
    r.noises_[n.first.as<std::string>()] = noise;
  }
  const bool cross_stencil = knob("curvature_estimator", "stencil") == "stencil" && knob("curvature_stencil", "cross") == "cross";
  const int default_resolution = std::stoi(knob("map_resolution", "256"));
  const std::string format = knob("atlas_format", "unorm8");
  const double steps = format == "unorm8" ? 255.0 : format == "unorm16" ? 65535.0 : 0.0;
  for (const auto& m : doc["maps"]) {
    const YAML::Node map = m.second;
    Map baked;
    baked.texels = exact_map(map, map_resolution(map, default_resolution, path.parent_path()), path.parent_path());
    // Quantized as the docs say the atlas format quantizes (exact_atlas_test checks that the
    // atlas holds these values): a quantized value map feeding a steep colour map is what the
    // shader evaluates.
    for (Value& t : baked.texels)
      for (double& c : t) c = steps > 0 ? std::round(std::clamp(c, 0.0, 1.0) * steps) / steps : static_cast<double>(static_cast<float>(c));
    baked.constant = map["interpolation"] && map["interpolation"].as<std::string>() == "constant";
    r.maps_[m.first.as<std::string>()] = std::move(baked);
  }
  for (const auto& l : doc["layers"]) {
    if (l["enabled"] && !l["enabled"].as<bool>()) continue;
    std::string error;
    auto behavior = parse_behavior(l["behavior"].as<std::string>(), error);
    if (!behavior) {
      why = "behavior '" + l["behavior"].as<std::string>() + "': " + error;
      return std::nullopt;
    }
    // perturb: [{offset: {noise, scale}}, {texture: {noise}}], in order: the same as wrapping
    // the behavior in offset() and texture() (style-format.md's table of perturbations).
    for (const auto& entry : l["perturb"]) {
      if (const YAML::Node o = entry["offset"])
        behavior = Expr{"offset", 0, {*behavior, Expr{o["noise"].as<std::string>(), 0, {}}, Expr{"", o["scale"].as<double>(), {}}}};
      else
        behavior = Expr{"texture", 0, {*behavior, Expr{entry["texture"]["noise"].as<std::string>(), 0, {}}}};
    }
    const bool curvature = l["behavior"].as<std::string>().find("curvature") != std::string::npos;
    if (!cross_stencil && curvature) {
      why = "curvature by another estimator or stencil than the cross";
      return std::nullopt;
    }
    r.uses_curvature_ = r.uses_curvature_ || curvature;
    Layer layer;
    layer.behavior = *behavior;
    if (l["value_map"]) layer.value_map = l["value_map"].as<std::string>();
    if (l["color_map"]) layer.color_map = l["color_map"].as<std::string>();
    if (l["blend"]) layer.blend = l["blend"].as<std::string>();
    if (l["opacity"]) layer.opacity = l["opacity"].as<double>();
    if (l["extend"]) layer.extend = l["extend"].as<double>();
    r.layers_.push_back(layer);
  }
  // quality.distance_passes changes only how near the flood comes to these exact distances.
  double widest = r.params_["contour_width"];
  bool sculpt = false;
  for (const Layer& l : r.layers_) {
    r.draws_outside_ = r.draws_outside_ || l.extend > 0;
    sculpt = sculpt || reads(l.behavior, "sculpt");
    r.uses_distance_ =
        r.uses_distance_ || l.extend > 0 || sculpt || reads(l.behavior, "contour") || reads(l.behavior, "outside");
    widest = std::max(widest, l.extend);
  }
  bool shadow = false;
  for (const Layer& l : r.layers_) shadow = shadow || reads(l.behavior, "shadow");
  if (shadow && !with_scene) {
    why = "shadow(L) casts rays against the mesh's triangles, which this check does not hand it (independent.Shadow* do)";
    return std::nullopt;
  }
  r.reach_ = quality && quality["distance_max"] ? quality["distance_max"].as<double>() : sculpt ? 540 : widest;
  if (r.uses_distance_ && knob("distance_resolution", "full") != "full") {
    why = "quality.distance_resolution: half";
    return std::nullopt;
  }
  return r;
}

void StyleReference::set_frame(const GBufferImages& g, const Vec3& centre, double radius, double map_bias) {
  frame_ = &g;
  centre_ = centre;
  radius_ = radius;
  map_bias_ = map_bias;
  noise_images_.clear();
  expr_images_.clear();
  lic_images_.clear();
  distance_ = uses_distance_ ? distance_frame(g) : DistanceFrame{};
}

StyleReference::Pixel StyleReference::pixel(int x, int y) const {
  const GBufferImages& g = *frame_;
  const float* n = g.normal.at(x, y);
  const float* p = g.view_position.at(x, y);
  Pixel px{x, y, {}, {}, {}};
  px.s.n = {n[0], n[1], n[2]};
  px.s.p = {p[0], p[1], p[2]};
  // Each image only where the style reads it (stylrun's debug views write what it drew).
  if (g.depth.width) {
    px.s.depth = g.depth.at(x, y)[0];
    if (uses_curvature_) px.s.kappa = mean_curvature(g, x, y, curvature_width_);
  }
  if (g.back_depth.width) px.s.back_depth = g.back_depth.at(x, y)[0];
  if (g.position.width) px.s.model = {g.position.at(x, y)[0], g.position.at(x, y)[1], g.position.at(x, y)[2]};
  px.n = unit(px.s.n, {0, 0, 1});
  px.v = unit({-px.s.p[0], -px.s.p[1], -px.s.p[2]}, {0, 0, 1});
  return px;
}

const std::vector<double>& StyleReference::image_of(const Expr& e) const {
  auto it = expr_images_.find(&e);
  if (it != expr_images_.end()) return it->second;
  const GBufferImages& g = *frame_;
  std::vector<double> img(static_cast<size_t>(g.normal.width) * g.normal.height, 0.0);  // 0 where not covered
  for (int y = 0; y < g.normal.height; ++y)
    for (int x = 0; x < g.normal.width; ++x)
      if (g.covered(x, y)) img[static_cast<size_t>(y) * g.normal.width + x] = eval(e, pixel(x, y));
  return expr_images_[&e] = std::move(img);
}

double StyleReference::noise_value(const std::string& name, const Expr& guide, const Pixel& p) const {
  const Noise& n = noises_.at(name);
  const GBufferImages& g = *frame_;
  const size_t w = g.normal.width, at = static_cast<size_t>(p.y) * w + p.x;
  auto& image = noise_images_[name];
  if (image.empty()) {
    image.assign(w * g.normal.height, 0.0);
    for (int y = 0; y < g.normal.height; ++y)
      for (int x = 0; x < g.normal.width; ++x) {
        if (!g.covered(x, y)) continue;
        const float* m = g.position.at(x, y);
        Vec3 q{m[0], m[1], m[2]};
        if (n.def.object_space)
          for (int i = 0; i < 3; ++i) q[i] = (q[i] - centre_[i]) / radius_;
        // The view's height at this depth, in object units (the depth from the view-space position).
        const double height = 2 * tan_half_fov_ * -g.view_position.at(x, y)[2] / radius_;
        image[static_cast<size_t>(y) * w + x] = n.def.screen_space ? zoom_noise_at(n.def, q, height) : noise_at(n.def, q);
      }
  }
  if (!n.lic) return image[at];
  auto& smeared = lic_images_[{name, &guide}];
  if (smeared.empty()) smeared.assign(image.size(), std::nan(""));
  if (std::isnan(smeared[at]))
    smeared[at] = lic_at(*n.lic, image, n.lic->tangent ? image : image_of(guide), g, p.x, p.y);
  return smeared[at];
}

double StyleReference::param(const std::string& name) const {
  if (auto it = params_.find(name); it != params_.end()) return it->second;
  throw std::out_of_range("params." + name + ": a param the independent reference does not know");
}

double StyleReference::eval(const Expr& e, const Pixel& px) const {
  if (e.name.empty()) return e.number;
  const Surface& s = px.s;
  const Vec3 &n = px.n, &v = px.v;
  const auto light = [&]() -> const Vec3& {
    // One-light shorthand: with exactly one light its name may be left out.
    if (e.args.empty()) return lights_.begin()->second;
    return lights_.at(e.args[0].name);
  };
  if (e.name == "diffuse") return 1 - acos_clamped(dot(n, light())) / kPi;
  if (e.name == "specular") {
    const Vec3& l = light();
    const Vec3 h = unit({l[0] + v[0], l[1] + v[1], l[2] + v[2]}, {0, 0, 0});  // h = 0 where l = -v
    return 1 - acos_clamped(dot(n, h)) / kPi;
  }
  if (e.name == "silhouette") return 1 - 2 * acos_clamped(std::max(dot(n, v), 0.0)) / kPi;
  if (e.name == "curvature") return 0.5 * (1 + std::tanh(param("curvature_scale") * s.kappa));
  if (e.name == "thickness")  // no back face drawn (an open mesh): thin
    return s.back_depth > 0 ? std::min(std::abs(s.depth - s.back_depth) / param("thickness_range"), 1.0) : 0.0;
  if (e.name == "contour") return contour_at(distance_, px.x, px.y, param("contour_width"), reach_);
  if (e.name == "outside") return px.outside;
  if (e.name == "sculpt") return sculpt_at(distance_, px.x, px.y, reach_);
  if (e.name == "shadow") {
    if (!scene_) throw std::logic_error("shadow(L) without a mesh to cast rays against (set_scene)");
    // The view-space normal back in model (= world) space: the view rotation's transpose.
    const auto& m = view_;
    const Vec3 nm{m[0] * n[0] + m[3] * n[1] + m[6] * n[2], m[1] * n[0] + m[4] * n[1] + m[7] * n[2],
                  m[2] * n[0] + m[5] * n[1] + m[8] * n[2]};
    const Vec3& l = e.args.empty() ? world_lights_.begin()->second : world_lights_.at(e.args[0].name);
    return scene_->visibility(s.model, nm, l, kShadowRayStart * radius_);
  }
  if (e.name == "multiply") {
    double p = 1;
    for (const Expr& a : e.args) p *= eval(a, px);
    return p;
  }
  if (e.name == "screen") {
    double p = 1;
    for (const Expr& a : e.args) p *= 1 - eval(a, px);
    return 1 - p;
  }
  if (e.name == "invert") return 1 - eval(e.args[0], px);
  if (e.name == "map") {
    const Map& m = maps_.at(e.args[1].name);
    return lookup(m.texels, m.constant, eval(e.args[0], px) + map_bias_)[0];
  }
  if (e.name == "offset")
    return std::clamp(eval(e.args[0], px) + e.args[2].number * (noise_value(e.args[1].name, e.args[0], px) - 0.5), 0.0, 1.0);
  if (e.name == "texture") return eval(e.args[0], px) * noise_value(e.args[1].name, e.args[0], px);
  throw std::runtime_error("unknown behavior " + e.name);
}

namespace {

// The contour pixels at exactly the squared distance of (x, y)'s nearest, the nearest first.
std::vector<std::pair<int, int>> tied_contours(const DistanceFrame& f, int x, int y) {
  const NearestSite& c = f.c(x, y);
  std::vector<std::pair<int, int>> out;
  if (!c.found()) return out;
  out.push_back({c.x, c.y});
  const long d2 = long{c.x - x} * (c.x - x) + long{c.y - y} * (c.y - y);
  const int r = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(d2))));
  for (int qy = std::max(0, y - r); qy <= std::min(f.height - 1, y + r); ++qy)
    for (int qx = std::max(0, x - r); qx <= std::min(f.width - 1, x + r); ++qx)
      if ((qx != c.x || qy != c.y) && f.contour[static_cast<size_t>(qy) * f.width + qx] &&
          long{qx - x} * (qx - x) + long{qy - y} * (qy - y) == d2)
        out.push_back({qx, qy});
  return out;
}

}  // namespace

size_t StyleReference::nearest_contours(int x, int y) const {
  if (!draws_outside_ || frame_->covered(x, y)) return 1;
  return std::max<size_t>(1, tied_contours(distance_, x, y).size());
}

Value StyleReference::shade(int x, int y) const { return shade(x, y, 0); }

Value StyleReference::shade(int x, int y, size_t k) const {
  Value stack{0, 0, 0, 0};  // straight colour and alpha, from transparent black
  if (draws_outside_ && !frame_->covered(x, y)) {
    // Beyond the silhouette an extending layer reads everything at c(p), and outside there; a
    // layer without extend, or farther than its extend, has alpha 0: it leaves the stack as is.
    const auto tied = tied_contours(distance_, x, y);
    NearestSite c = distance_.c(x, y);
    if (k < tied.size()) c.x = tied[k].first, c.y = tied[k].second;
    for (const Layer& l : layers_) {
      if (!(l.extend > 0) || !within_extend(distance_, x, y, l.extend, reach_)) continue;
      Pixel px = pixel(c.x, c.y);
      px.outside = outside_at(distance_, x, y, l.extend, reach_);
      composite(l, px, stack);
    }
    return stack;
  }
  const Pixel px = pixel(x, y);
  for (const Layer& l : layers_) composite(l, px, stack);
  return stack;
}

void StyleReference::composite(const Layer& l, const Pixel& px, Value& stack) const {
  double value = eval(l.behavior, px);
  if (!l.value_map.empty()) {
    const Map& m = maps_.at(l.value_map);
    value = lookup(m.texels, m.constant, value + map_bias_)[0];
  }
  Value src{value, value, value, 1};
  if (!l.color_map.empty()) {
    const Map& m = maps_.at(l.color_map);
    src = lookup(m.texels, m.constant, value + map_bias_);
  }
  const double as = src[3] * l.opacity, ab = stack[3];
  const double ao = as + ab * (1 - as);
  Value out{0, 0, 0, ao};
  for (int c = 0; c < 3; ++c) {
    const double cm = (1 - ab) * src[c] + ab * blend(l.blend, stack[c], src[c]);
    out[c] = ao > 0 ? (as * cm + (1 - as) * ab * stack[c]) / ao : 0;
  }
  stack = out;
}

}  // namespace independent
