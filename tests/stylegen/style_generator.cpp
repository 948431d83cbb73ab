#include "style_generator.h"

#include <algorithm>
#include <cmath>

namespace stylegen {

Rng::Rng(uint64_t seed) : engine_(seed) {}
uint64_t Rng::next() { return engine_(); }
double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
double Rng::log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
int Rng::integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
bool Rng::chance(double p) { return uniform() < p; }
double Rng::rounded(double lo, double hi, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::clamp(std::round(uniform(lo, hi) * scale) / scale, lo, hi);
}

namespace {

template <class T>
const T& pick(Rng& r, const std::vector<T>& v) {
  return v[static_cast<size_t>(r.integer(0, static_cast<int>(v.size()) - 1))];
}

// Index by weight.
size_t weighted(Rng& r, const std::vector<double>& w) {
  double total = 0;
  for (double x : w) total += x;
  double u = r.uniform(0, total);
  for (size_t i = 0; i < w.size(); ++i) {
    if (u < w[i]) return i;
    u -= w[i];
  }
  return w.size() - 1;
}

// Identifiers of every allowed shape: a letter or '_', then letters, digits, '_' or '-'.
const std::vector<std::string> kLightNames = {"key", "fill", "rim_light", "back", "kicker-2", "_sun", "L3"};
const std::vector<std::string> kMapNames = {"toon", "ramp", "rim", "bands", "key", "m_1", "soft-step", "_ink", "tone2", "gloss"};
const std::vector<std::string> kNoiseNames = {"grain", "cells", "n-1", "_strokes", "key", "fbm3"};

const ParamGrammar kParamGrammar[] = {
    {"curvature_scale", 0.6,
     [](Rng& r) { return r.chance(0.05) ? 1000.0 : std::round(r.log_uniform(0.02, 20) * 1000) / 1000; }},
    {"thickness_range", 0.4, [](Rng& r) { return std::round(r.log_uniform(0.1, 5) * 1000) / 1000; }},
    {"contour_width", 0.1,
     [](Rng& r) { return r.chance(0.05) ? 256.0 : std::round(r.log_uniform(0.5, 64) * 1000) / 1000; }, true},
};

// Pixels at 1080 lines, in (0, 256]: under a pixel of the sample's 40-line images to beyond its objects.
double extend_width(Rng& r) { return r.chance(0.1) ? 256.0 : std::round(r.log_uniform(0.5, 256) * 10) / 10; }

class Generator {
 public:
  Generator(uint64_t seed, const GeneratorOptions& o)
      : r_(seed), later_(seed ^ 0x6a09e667f3bcc909ull), surface_(seed ^ 0xbb67ae8584caa73bull), o_(o) {}

  StyleModel run() {
    if (r_.chance(0.3)) s_.name = "gen-style " + std::to_string(r_.integer(0, 99999));
    if (r_.chance(0.2)) s_.description = "generated: \"quotes\", colons: and # hashes";
    lights();
    params();
    maps();
    noises();
    quality();
    const int layers = r_.integer(1, o_.max_layers);
    for (int i = 0; i < layers; ++i) s_.layers.push_back(layer(i));
    distance_quality();
    surface_quality();
    return std::move(s_);
  }

 private:
  void lights() {
    const size_t n = weighted(r_, {0.05, 0.5, 0.3, 0.15});
    std::vector<std::string> names = kLightNames;
    for (size_t i = 0; i < n; ++i) {
      Light l;
      const size_t k = static_cast<size_t>(r_.integer(0, static_cast<int>(names.size()) - 1));
      l.name = names[k];
      names.erase(names.begin() + static_cast<long>(k));
      l.angles = r_.chance(0.6);
      if (l.angles) {
        l.azimuth = r_.chance(0.1) ? r_.rounded(-3600, 3600, 1) : r_.rounded(-180, 360, 1);
        l.elevation = r_.chance(0.1) ? pick(r_, std::vector<double>{-90, 90, 0}) : r_.rounded(-90, 90, 1);
      } else {
        do {
          for (double& c : l.direction) c = r_.rounded(-1, 1, 2);
        } while (std::hypot(l.direction[0], l.direction[1], l.direction[2]) < 0.05);
        if (r_.chance(0.15)) l.direction = {0, 0, r_.chance(0.5) ? 1.0 : -1.0};  // head-on and exactly behind
      }
      if (r_.chance(0.3)) l.intensity = r_.rounded(0, 4, 2);
      s_.lights.push_back(l);
    }
  }

  void params() {
    for (const ParamGrammar& p : kParamGrammar) {
      Rng& r = p.later ? later_ : r_;
      if (r.chance(p.chance)) s_.params.emplace_back(p.name, p.draw(r));
    }
  }

  Value value(bool color) {
    Value v;
    v.color = color;
    if (!color) {
      v.rgba[0] = r_.chance(0.2) ? (r_.chance(0.5) ? 0.0 : 1.0) : r_.rounded(0, 1);
      return v;
    }
    v.spelling = static_cast<Value::Spelling>(r_.integer(0, 3));
    const bool hex = v.spelling == Value::Spelling::Hex6 || v.spelling == Value::Spelling::Hex8;
    for (int c = 0; c < 4; ++c) v.rgba[c] = hex ? r_.integer(0, 255) / 255.0 : r_.rounded(0, 1);
    // Mostly opaque colours (the common case, and what the opacity-split rewrite needs).
    if (v.spelling == Value::Spelling::Hex6 || v.spelling == Value::Spelling::List3 || r_.chance(0.5)) v.rgba[3] = 1;
    return v;
  }

  MapDef map(const std::string& name, bool color) {
    MapDef m;
    m.name = name;
    m.color = color;
    m.flow = r_.chance(0.6);
    const int n = r_.integer(1, 6);
    std::vector<double> pos;
    for (int i = 0; i < n; ++i) pos.push_back(r_.rounded(0, 1));
    if (r_.chance(0.4) && n >= 2) pos.front() = 0, pos.back() = 1;
    std::sort(pos.begin(), pos.end());
    if (n >= 3 && r_.chance(0.3)) {  // a hard step: two stops at one position
      const int k = r_.integer(1, n - 1);
      pos[static_cast<size_t>(k)] = pos[static_cast<size_t>(k - 1)];
    }
    std::sort(pos.begin(), pos.end());
    for (double p : pos) m.stops.push_back({p, value(color)});
    const size_t interp = weighted(r_, {0.4, 0.25, 0.2, 0.15});
    if (interp > 0) m.interpolation = std::vector<std::string>{"linear", "smooth", "constant"}[interp - 1];
    if (r_.chance(0.3)) {
      const int ops = r_.integer(1, 3);
      for (int i = 0; i < ops; ++i) {
        PaintOp p;
        p.tool = static_cast<PaintOp::Tool>(weighted(r_, {1, 1, 1}));
        double a = r_.rounded(0, 1), b = r_.rounded(0, 1);
        if (a > b) std::swap(a, b);
        if (r_.chance(0.1)) b = a;  // an empty-width range
        p.from_param = a;
        p.to_param = b;
        p.value = value(color);
        p.from = value(color);
        p.to = value(color);
        p.sigma = r_.chance(0.1) ? 1.0 : r_.rounded(0.005, 0.3);
        m.paint.push_back(p);
      }
    }
    if (r_.chance(0.3)) m.resolution = pick(r_, std::vector<int>{2, 3, 7, 16, 64, 255, 256, 1000, 4096});
    return m;
  }

  void maps() {
    std::vector<std::string> names = kMapNames;
    const int values = r_.integer(0, 3), colors = r_.integer(0, 3);
    for (int i = 0; i < values + colors; ++i) {
      const size_t k = static_cast<size_t>(r_.integer(0, static_cast<int>(names.size()) - 1));
      MapDef m = map(names[k], i >= values);
      names.erase(names.begin() + static_cast<long>(k));
      (m.color ? color_maps_ : value_maps_).push_back(m.name);
      s_.maps.push_back(std::move(m));
    }
  }

  void noises() {
    const int n = static_cast<int>(weighted(r_, {0.45, 0.3, 0.15, 0.1}));
    std::vector<std::string> names = kNoiseNames;
    const int lic_index = r_.chance(o_.lic_chance) && n > 0 ? r_.integer(0, n - 1) : -1;
    for (int i = 0; i < n; ++i) {
      NoiseDef d;
      const size_t k = static_cast<size_t>(r_.integer(0, static_cast<int>(names.size()) - 1));
      d.name = names[k];
      names.erase(names.begin() + static_cast<long>(k));
      d.cellular = r_.chance(0.4);
      if (r_.chance(0.8)) d.frequency = std::round(r_.log_uniform(0.3, 40) * 100) / 100;
      if (!d.cellular) {
        if (r_.chance(0.6)) d.octaves = r_.chance(0.05) ? 16 : r_.integer(1, 6);
        if (r_.chance(0.4)) d.lacunarity = r_.rounded(1, 4, 2);
        if (r_.chance(0.4)) d.gain = r_.rounded(0, 1, 2);
      } else if (r_.chance(0.6)) {
        d.regularity = r_.rounded(0, 1, 2);
      }
      if (r_.chance(0.5)) d.amplitude = r_.chance(0.05) ? r_.rounded(2, 16, 1) : r_.rounded(0, 2, 2);
      if (r_.chance(0.6)) d.seed = static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(r_.next())));
      if (i == lic_index) {
        Lic l;
        if (r_.chance(0.8)) l.field = r_.chance(0.5) ? "gradient" : "tangent";
        if (r_.chance(0.7)) l.rotate = r_.chance(0.5) ? 0 : 90;
        if (r_.chance(0.8)) l.length = r_.rounded(0.5, 40, 1);
        if (r_.chance(0.8)) l.steps = r_.integer(1, 12);
        d.lic = l;
        lic_noises_.push_back(d.name);
      } else {
        plain_noises_.push_back(d.name);
        // Zoom-coherent gradient noise (no LIC, no cellular: both are errors there).
        if (!d.cellular && r_.chance(0.15)) d.space = "screen";
      }
      s_.noises.push_back(std::move(d));
    }
  }

  void quality() {
    if (!r_.chance(0.5)) return;
    Quality q;
    if (r_.chance(0.4)) q.map_resolution = pick(r_, std::vector<int>{16, 17, 100, 256, 1024, 4096});
    if (r_.chance(0.4)) q.atlas_format = pick(r_, std::vector<std::string>{"unorm8", "unorm16", "float32"});
    if (r_.chance(0.4)) q.acos = r_.chance(0.7) ? "approx" : "exact";
    if (r_.chance(0.4)) q.acos_degree = r_.integer(1, 7);
    if (r_.chance(0.3)) q.precision = r_.chance(0.5) ? "high" : "medium";
    if (r_.chance(0.3)) q.noise_octaves_max = r_.integer(1, 16);
    if (r_.chance(0.3)) q.lic_steps_scale = pick(r_, std::vector<double>{0.1, 0.25, 0.5, 1, 2, 4});
    // The knobs the reference follows (curvature_mapping: rational and acos: builtin are
    // approximations it does not, measured in docs/accuracy-vs-time.md instead).
    if (r_.chance(0.3)) q.lic_field = r_.chance(0.5) ? "half" : "full";
    if (r_.chance(0.2)) q.noise_subpixel = r_.chance(0.5) ? "drop" : "keep";
    if (r_.chance(0.2)) q.map_filter = pick(r_, std::vector<std::string>{"auto", "nearest", "linear"});
    if (r_.chance(0.2)) q.curvature_stencil = r_.chance(0.5) ? "box" : "cross";
    if (r_.chance(0.2)) q.curvature_width = r_.integer(1, 2);
    s_.quality = q;
  }

  // The distance passes' knobs, in styles that run them.
  void distance_quality() {
    if (!uses_distance(s_) || !later_.chance(0.6)) return;
    Quality& q = s_.quality ? *s_.quality : s_.quality.emplace();
    if (later_.chance(0.5)) q.distance_max = pick(later_, std::vector<double>{1, 6.5, 24, 100, 540, 1080});
    if (later_.chance(0.5)) q.distance_passes = pick(later_, std::vector<std::string>{"jfa", "jfa+1", "1+jfa"});
    if (later_.chance(0.5)) q.distance_resolution = later_.chance(0.5) ? "half" : "full";
  }

  // quality.surface_scale, from a stream of its own: the styles drawn before it stay as they were.
  void surface_quality() {
    if (!surface_.chance(0.1)) return;
    Quality& q = s_.quality ? *s_.quality : s_.quality.emplace();
    q.surface_scale = pick(surface_, std::vector<double>{0.01, 0.05, 0.2, 1});
  }

  std::string constant_text(double v) {
    // The grammar's number forms: sign, leading/trailing dot, exponent.
    char buf[32];
    switch (r_.integer(0, 4)) {
      case 0: std::snprintf(buf, sizeof buf, "+%g", v); return buf;
      case 1: std::snprintf(buf, sizeof buf, "%.3e", v); return buf;
      case 2:
        if (v > 0 && v < 1) {
          std::snprintf(buf, sizeof buf, "%.3f", v);
          return std::string(buf + 1);  // ".250"
        }
        return v == 1 ? "1." : "0.";
      default: std::snprintf(buf, sizeof buf, "%g", v); return buf;
    }
  }

  Expr leaf() {
    using K = Expr::Kind;
    const bool lit = !s_.lights.empty();
    Expr e;
    e.kind = static_cast<K>(weighted(r_, {0.4, lit ? 3.0 : 0, lit ? 2.0 : 0, 2, 2, 1}));
    if (e.kind == K::Constant) {
      e.value = r_.chance(0.3) ? static_cast<double>(r_.integer(0, 1)) : r_.rounded(0, 1);
      e.constant_text = constant_text(e.value);
    } else if (e.kind == K::Diffuse || e.kind == K::Specular) {
      if (s_.lights.size() == 1 && r_.chance(0.5)) e.bare = r_.chance(0.5);  // one-light shorthand
      else e.ref = pick(r_, s_.lights).name;
    } else {
      e.bare = r_.chance(0.7);
    }
    // After the leaf's own draws: the rest of the style is the one it would be without this.
    if (later_.chance(extend_ ? 0.4 : 0.02)) {
      Expr d;
      d.kind = extend_ && later_.chance(0.7) ? K::Outside : later_.chance(0.5) ? K::Contour : K::Sculpt;
      d.bare = later_.chance(0.7);
      return d;
    }
    return e;
  }

  struct Built {
    Expr e;
    bool lic = false;  // contains a smeared noise
  };

  // A noise for offset/texture: a smeared one only along a guide without smearing (the rule of
  // docs/style-format.md "Noise"), else a plain one. Empty when none fits.
  std::string noise_for(bool guide_has_lic) {
    if (!lic_noises_.empty() && !guide_has_lic && r_.chance(0.5)) return pick(r_, lic_noises_);
    if (!plain_noises_.empty()) return pick(r_, plain_noises_);
    return "";
  }

  double offset_scale() {
    if (r_.chance(0.05)) return r_.chance(0.5) ? 16.0 : -16.0;
    return r_.chance(0.1) ? r_.rounded(-16, 16, 1) : r_.rounded(-1, 1, 2);
  }

  Built expr(int depth) {
    using K = Expr::Kind;
    if (depth <= 0 || r_.chance(0.35)) return {leaf(), false};
    const bool has_noise = !s_.noises.empty();
    const K kind = std::vector<K>{K::Multiply, K::Screen, K::Invert, K::Map, K::Offset, K::Texture}[weighted(
        r_, {3, 2, 1.5, value_maps_.empty() ? 0.0 : 3.0, has_noise ? 1.5 : 0.0, has_noise ? 1.0 : 0.0})];
    Built b;
    b.e.kind = kind;
    b.e.parenthesized = r_.chance(0.1);
    const int arity = kind == K::Multiply || kind == K::Screen ? static_cast<int>(weighted(r_, {0, 1, 4, 2})) : 1;
    for (int i = 0; i < arity; ++i) {
      Built a = expr(depth - 1);
      b.lic = b.lic || a.lic;
      b.e.args.push_back(std::move(a.e));
    }
    if (kind == K::Multiply) b.e.infix = arity >= 2 && r_.chance(0.4);
    if (kind == K::Map) b.e.ref = pick(r_, value_maps_);
    if (kind == K::Offset || kind == K::Texture) {
      b.e.ref = noise_for(b.lic);
      if (b.e.ref.empty()) {  // only a smeared noise, and the guide is smeared: plain invert instead
        b.e.kind = K::Invert;
        return b;
      }
      if (s_.find_noise(b.e.ref)->lic) b.lic = true;
      if (kind == K::Offset) {
        b.e.value = offset_scale();
        char buf[32];
        std::snprintf(buf, sizeof buf, r_.chance(0.2) ? "%+g" : "%g", b.e.value);
        b.e.constant_text = buf;
      }
    }
    return b;
  }

  Layer layer(int index) {
    Layer l;
    if (later_.chance(0.04)) l.extend = extend_width(later_);
    extend_ = l.extend.has_value();
    l.flow = r_.chance(0.5);
    if (r_.chance(0.5)) l.name = "layer " + std::to_string(index) + (r_.chance(0.3) ? ": top" : "");
    Built b = expr(r_.integer(0, o_.max_depth));
    l.behavior = std::move(b.e);
    bool lic = b.lic;
    if (!s_.noises.empty() && r_.chance(0.25)) {
      const int n = r_.integer(1, 2);
      for (int i = 0; i < n; ++i) {
        Perturb p;
        p.noise = noise_for(lic);
        if (p.noise.empty()) break;
        if (s_.find_noise(p.noise)->lic) lic = true;
        p.offset = r_.chance(0.6);
        if (p.offset) p.scale = offset_scale();
        l.perturb.push_back(p);
      }
    }
    if (!value_maps_.empty() && r_.chance(0.3)) l.value_map = pick(r_, value_maps_);
    if (!color_maps_.empty() && r_.chance(0.7)) l.color_map = pick(r_, color_maps_);
    if (r_.chance(0.7)) l.blend = pick(r_, std::vector<std::string>{"normal", "multiply", "screen", "overlay", "add"});
    if (r_.chance(0.4)) l.opacity = r_.chance(0.2) ? static_cast<double>(r_.integer(0, 1)) : r_.rounded(0, 1);
    if (r_.chance(0.15)) l.enabled = !r_.chance(0.5);
    return l;
  }

  Rng r_;
  // The features added after the fixed-seed sample was first checked (the distance
  // parametrizations, extend, their param and knobs) draw from a stream of their own, as
  // generate_scene does: a style that draws none of them is the one it was before.
  Rng later_;
  Rng surface_;
  GeneratorOptions o_;
  bool extend_ = false;  // the layer being drawn has `extend`: `outside` may appear in it
  StyleModel s_;
  std::vector<std::string> value_maps_, color_maps_, lic_noises_, plain_noises_;
};

}  // namespace

std::span<const ParamGrammar> param_grammar() { return kParamGrammar; }

StyleModel generate(uint64_t seed, const GeneratorOptions& options) { return Generator(seed, options).run(); }

Scene generate_scene(uint64_t seed) {
  // A stream of its own, so changing the style generator leaves the scenes alone.
  Rng r(seed ^ 0x9e3779b97f4a7c15ull);
  Scene s;
  s.mesh = pick(r, std::vector<std::string>{"builtin:sphere", "builtin:torus", "builtin:knot", "builtin:knot", "builtin:plane"});
  s.azimuth_deg = static_cast<float>(r.rounded(-180, 180, 0));
  s.elevation_deg = static_cast<float>(r.rounded(-60, 60, 0));
  return s;
}

const std::vector<NotGenerated>& ops_not_generated() {
  static const std::vector<NotGenerated> list = {
      {"shadow", "the generated styles' runs compare stylrun with the independent reference on the G-buffer alone, and "
                 "shadow(L)'s reference casts rays against the mesh's triangles (tests/independent/shadow_reference.h), "
                 "which those runs do not hand it yet; its own checks are independent.Shadow*"},
  };
  return list;
}

}  // namespace stylegen
