#include "rewrites.h"

#include <algorithm>
#include <functional>

#include "style_generator.h"

namespace stylegen {
namespace {

void collect(Expr& e, std::vector<Expr*>& out) {
  out.push_back(&e);
  for (Expr& a : e.args) collect(a, out);
}

// The nodes of the enabled layers (a rewrite of a disabled layer could not show), else of all.
std::vector<Expr*> all_nodes(StyleModel& s) {
  std::vector<Expr*> out;
  for (Layer& l : s.layers)
    if (l.enabled.value_or(true)) collect(l.behavior, out);
  if (out.empty())
    for (Layer& l : s.layers) collect(l.behavior, out);
  return out;
}

Expr* pick_node(Rng& r, StyleModel& s, const std::function<bool(const Expr&)>& fits) {
  std::vector<Expr*> nodes;
  for (Expr* e : all_nodes(s))
    if (fits(*e)) nodes.push_back(e);
  if (nodes.empty()) return nullptr;
  return nodes[static_cast<size_t>(r.integer(0, static_cast<int>(nodes.size()) - 1))];
}

bool commute(Rng& r, StyleModel& s, std::string& what) {
  Expr* e = pick_node(r, s, [](const Expr& x) {
    return (x.kind == Expr::Kind::Multiply || x.kind == Expr::Kind::Screen) && x.args.size() >= 2;
  });
  if (!e) return false;
  const std::string before = to_text(*e);
  std::vector<Expr> args = e->args;
  // A permutation that moves something: reverse, or rotate by one.
  if (r.chance(0.5)) std::reverse(args.begin(), args.end());
  else std::rotate(args.begin(), args.begin() + 1, args.end());
  e->args = std::move(args);
  if (e->kind == Expr::Kind::Multiply && r.chance(0.3)) e->infix = !e->infix;  // a * b is multiply(a, b)
  what = "commute: " + before + " -> " + to_text(*e);
  return true;
}

const std::string kIdentity = "identity_gen";

void add_identity_map(Rng& r, StyleModel& s) {
  if (s.find_map(kIdentity)) return;
  MapDef m;
  m.name = kIdentity;
  m.stops.push_back({0, Value{}});
  const double mid = r.rounded(0.05, 0.95);
  if (r.chance(0.4)) {
    Stop st;
    st.position = mid;
    st.value.rgba[0] = mid;
    m.stops.push_back(st);
  }
  Stop last;
  last.position = 1;
  last.value.rgba[0] = 1;
  m.stops.push_back(last);
  if (r.chance(0.5)) m.interpolation = "linear";
  if (r.chance(0.3)) m.resolution = r.integer(2, 64);  // any resolution: the lookup is removed
  m.flow = r.chance(0.5);
  s.maps.push_back(m);
}

bool identity_map(Rng& r, StyleModel& s, std::string& what) {
  add_identity_map(r, s);
  std::vector<Layer*> free_layers;
  for (Layer& l : s.layers)
    if (!l.value_map) free_layers.push_back(&l);
  if (!free_layers.empty() && r.chance(0.3)) {
    Layer* l = free_layers[static_cast<size_t>(r.integer(0, static_cast<int>(free_layers.size()) - 1))];
    l->value_map = kIdentity;
    what = "identity value_map on layer with behavior " + to_text(l->behavior);
    return true;
  }
  Expr* e = pick_node(r, s, [](const Expr&) { return true; });
  Expr wrapped;
  wrapped.kind = Expr::Kind::Map;
  wrapped.ref = kIdentity;
  wrapped.args.push_back(*e);
  what = "identity map around " + to_text(*e);
  *e = std::move(wrapped);
  return true;
}

bool double_invert(Rng& r, StyleModel& s, std::string& what) {
  Expr* e = pick_node(r, s, [](const Expr&) { return true; });
  Expr inner;
  inner.kind = Expr::Kind::Invert;
  inner.args.push_back(*e);
  Expr outer;
  outer.kind = Expr::Kind::Invert;
  outer.args.push_back(std::move(inner));
  what = "invert(invert(" + to_text(*e) + "))";
  *e = std::move(outer);
  return true;
}

bool opaque(const Value& v) { return !v.color || v.rgba[3] == 1; }

bool opaque_color(const StyleModel& s, const Layer& l) {
  if (!l.color_map) return true;  // grey (v, v, v, 1)
  const MapDef* m = s.find_map(*l.color_map);
  if (!m) return false;
  for (const Stop& st : m->stops)
    if (!opaque(st.value)) return false;
  for (const PaintOp& p : m->paint) {
    if (p.tool == PaintOp::Tool::Flat && !opaque(p.value)) return false;
    if (p.tool == PaintOp::Tool::Gradient && (!opaque(p.from) || !opaque(p.to))) return false;
  }
  return true;  // blur averages opaque texels: still opaque
}

bool split_opacity(Rng& r, StyleModel& s, std::string& what) {
  std::vector<size_t> fits;
  for (size_t i = 0; i < s.layers.size(); ++i) {
    const Layer& l = s.layers[i];
    if (l.enabled.value_or(true) && l.blend.value_or("normal") == "normal" && opaque_color(s, l) && s.layers.size() < 64)
      fits.push_back(i);
  }
  if (fits.empty()) return false;
  // Prefer a layer that shows: splitting opacity 0 is trivially exact.
  std::vector<size_t> visible;
  for (size_t k : fits)
    if (s.layers[k].opacity.value_or(1) > 0) visible.push_back(k);
  if (!visible.empty()) fits = visible;
  const size_t i = fits[static_cast<size_t>(r.integer(0, static_cast<int>(fits.size()) - 1))];
  Layer first = s.layers[i];
  const double o = first.opacity.value_or(1);
  // o1 <= o keeps o2 = 1 - (1 - o) / (1 - o1) in [0, 1].
  const double o1 = std::round(o * r.uniform(0.2, 0.8) * 1000) / 1000;
  const double o2 = std::clamp(1 - (1 - o) / (1 - o1), 0.0, 1.0);
  Layer second = first;
  first.opacity = o1;
  second.opacity = o2;
  if (second.name) {  // a fresh name: the layer may have been split before
    auto taken = [&](const std::string& n) {
      for (const Layer& l : s.layers)
        if (l.name == n) return true;
      return false;
    };
    int k = 1;
    while (taken(*first.name + " (split " + std::to_string(k) + ")")) ++k;
    second.name = *first.name + " (split " + std::to_string(k) + ")";
  }
  what = "split opacity " + std::to_string(o) + " of layer " + std::to_string(i) + " into " + std::to_string(o1) +
         " and " + std::to_string(o2);
  s.layers[i] = first;
  s.layers.insert(s.layers.begin() + static_cast<long>(i) + 1, second);
  return true;
}

}  // namespace

RewrittenStyle rewrite(const StyleModel& style, uint64_t seed) {
  Rng r(seed ^ 0x5bd1e995d3c6a7b1ull);
  RewrittenStyle out{style, {}};
  using Fn = bool (*)(Rng&, StyleModel&, std::string&);
  const Fn kinds[] = {commute, identity_map, double_invert, split_opacity};
  const int wanted = r.integer(1, 3);
  for (int attempt = 0; attempt < 12 && static_cast<int>(out.applied.size()) < wanted; ++attempt) {
    std::string what;
    if (kinds[r.integer(0, 3)](r, out.style, what)) out.applied.push_back(what);
  }
  return out;
}

}  // namespace stylegen
