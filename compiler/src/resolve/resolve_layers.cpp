#include "diag/suggest.h"
#include "expr/expr_parser.h"
#include "resolve/keys.h"
#include "resolve/resolve_behavior.h"
#include "resolve/sections.h"
#include "resolve/values.h"

namespace stylc {
namespace {

struct LayerDraft {
  Layer layer;
  const SNode* name = nullptr;
  const SNode* behavior = nullptr;
  const SNode* value_map = nullptr;
  const SNode* perturb = nullptr;
  const SNode* color_map = nullptr;
};

const KeyRule<LayerDraft> kLayerKeys[] = {
    {"name", false, [](ResolveContext&, const SNode& v, LayerDraft& d) { d.name = &v; }},
    {"behavior", true, [](ResolveContext&, const SNode& v, LayerDraft& d) { d.behavior = &v; }},
    {"value_map", false, [](ResolveContext&, const SNode& v, LayerDraft& d) { d.value_map = &v; }},
    {"perturb", false, [](ResolveContext&, const SNode& v, LayerDraft& d) { d.perturb = &v; }},
    {"color_map", false, [](ResolveContext&, const SNode& v, LayerDraft& d) { d.color_map = &v; }},
    {"blend", false,
     [](ResolveContext& ctx, const SNode& v, LayerDraft& d) {
       if (auto i = read_enum(ctx, v, "blend mode", {"normal", "multiply", "screen", "overlay", "add"}))
         d.layer.blend = static_cast<BlendMode>(*i);
     }},
    {"opacity", false,
     [](ResolveContext& ctx, const SNode& v, LayerDraft& d) {
       if (auto x = read_number(ctx, v, "opacity", Range{0, 1})) d.layer.opacity = *x;
     }},
    {"enabled", false,
     [](ResolveContext& ctx, const SNode& v, LayerDraft& d) {
       if (auto b = read_bool(ctx, v, "'enabled'")) d.layer.enabled = *b;
     }},
    {"extend", false,
     [](ResolveContext& ctx, const SNode& v, LayerDraft& d) {
       if (auto x = read_number(ctx, v, "extend", Range{0, 256, true})) {
         d.layer.extend = *x;
         d.layer.extend_span = v.span;
       }
     }},
};

// The first `outside` in a behavior, or nullptr.
const Behavior* find_outside(const Behavior& b) {
  if (b.op == Behavior::Op::Parametrization && b.parametrization == ir::Op::Outside) return &b;
  for (const Behavior& a : b.args)
    if (const Behavior* o = find_outside(a)) return o;
  return nullptr;
}

// A map reference given as a YAML value (value_map:, color_map:), checked for its kind.
int map_ref(ResolveContext& ctx, const SNode& v, MapKind want, const char* key) {
  auto name = read_string(ctx, v, std::string("'") + key + "'");
  if (!name) return -1;
  const auto& maps = ctx.style.maps;
  for (size_t i = 0; i < maps.size(); ++i) {
    if (maps[i].name != *name) continue;
    if (maps[i].broken) return -1;
    if (maps[i].kind != want) {
      auto& d = ctx.diags.error(v.span, std::string("'") + *name + "' is a " +
                                            (maps[i].kind == MapKind::Color ? "color" : "value") + " map; '" + key +
                                            "' needs a " + (want == MapKind::Color ? "color" : "value") + " map");
      Diagnostics::note(d, maps[i].span, "'" + *name + "' is defined here");
      return -1;
    }
    return static_cast<int>(i);
  }
  auto& d = ctx.diags.error(v.span, "unknown map '" + *name + "'");
  std::vector<std::string> names;
  for (const auto& m : maps)
    if (m.kind == want) names.push_back(m.name);
  if (auto m = closest_match(*name, names)) Diagnostics::note(d, v.span, "did you mean '" + *m + "'?");
  return -1;
}

int noise_ref(ResolveContext& ctx, const SNode& v) {
  auto name = read_string(ctx, v, "'noise'");
  if (!name) return -1;
  std::vector<std::string> names;
  for (size_t i = 0; i < ctx.style.noises.size(); ++i) {
    if (ctx.style.noises[i].name == *name) return static_cast<int>(i);
    names.push_back(ctx.style.noises[i].name);
  }
  auto& d = ctx.diags.error(v.span, "unknown noise '" + *name + "'");
  if (auto m = closest_match(*name, names)) Diagnostics::note(d, v.span, "did you mean '" + *m + "'?");
  else if (names.empty()) Diagnostics::note(d, v.span, "the style defines no 'noise'");
  return -1;
}

struct PerturbDraft {
  int noise = -1;
  double scale = 0;
  bool scale_set = false;
};

const KeyRule<PerturbDraft> kOffsetKeys[] = {
    {"noise", true, [](ResolveContext& ctx, const SNode& v, PerturbDraft& p) { p.noise = noise_ref(ctx, v); }},
    {"scale", true,
     [](ResolveContext& ctx, const SNode& v, PerturbDraft& p) {
       if (auto s = read_number(ctx, v, "offset scale", Range{-16, 16})) {
         p.scale = *s;
         p.scale_set = true;
       }
     }},
};
const KeyRule<PerturbDraft> kTextureKeys[] = {
    {"noise", true, [](ResolveContext& ctx, const SNode& v, PerturbDraft& p) { p.noise = noise_ref(ctx, v); }},
};

bool apply_perturb(ResolveContext& ctx, const SNode& list, Behavior& behavior) {
  if (!list.is_sequence()) {
    ctx.diags.error(list.span, "expected a list of perturbations for 'perturb', got " + list.describe());
    return false;
  }
  bool ok = true;
  for (const SNode& item : list.items) {
    if (!item.is_map() || item.entries.size() != 1 || !item.entries[0].first.is_scalar()) {
      ctx.diags.error(item.span, "a perturbation is { offset: { noise: N, scale: S } } or { texture: { noise: N } }");
      ok = false;
      continue;
    }
    const auto& [key, value] = item.entries[0];
    PerturbDraft p;
    Behavior b;
    b.span = key.span;
    if (key.scalar == "offset") {
      b.op = Behavior::Op::Offset;
      if (!process_keys<PerturbDraft>(ctx, value, "'offset' perturbation", kOffsetKeys, p) || p.noise < 0 || !p.scale_set) {
        ok = false;
        continue;
      }
      b.value = p.scale;
    } else if (key.scalar == "texture") {
      b.op = Behavior::Op::Texture;
      if (!process_keys<PerturbDraft>(ctx, value, "'texture' perturbation", kTextureKeys, p) || p.noise < 0) {
        ok = false;
        continue;
      }
    } else {
      auto& d = ctx.diags.error(key.span, "unknown perturbation '" + key.scalar + "'; expected offset or texture");
      if (auto m = closest_match(key.scalar, {"offset", "texture"})) Diagnostics::note(d, key.span, "did you mean '" + *m + "'?");
      ok = false;
      continue;
    }
    b.ref = p.noise;
    b.args.push_back(std::move(behavior));
    behavior = std::move(b);
  }
  return ok;
}

// Names given so far, with their spans, including layers that had errors.
using NameList = std::vector<std::pair<std::string, Span>>;

void resolve_layer(ResolveContext& ctx, const SNode& item, size_t index, NameList& names) {
  LayerDraft d;
  d.layer.span = item.span;
  d.layer.name = "layer" + std::to_string(index + 1);
  const size_t errors = ctx.diags.error_count();
  if (!process_keys<LayerDraft>(ctx, item, "layer " + std::to_string(index + 1), kLayerKeys, d)) return;
  if (d.name) {
    if (auto n = read_name(ctx, *d.name, "layer 'name'")) d.layer.name = *n;
  }
  for (const auto& [other, span] : names) {
    if (other == d.layer.name) {
      auto& diag = ctx.diags.error(d.name ? d.name->span : item.span, "duplicate layer name '" + other + "'");
      Diagnostics::note(diag, span, "first used here");
      break;
    }
  }
  names.emplace_back(d.layer.name, d.name ? d.name->span : item.span);
  std::optional<Behavior> behavior;
  if (d.behavior->is_scalar()) {
    Span origin{d.behavior->span.line, d.behavior->text_column, 1};
    if (auto syntax = parse_expression(d.behavior->scalar, origin, ctx.diags)) behavior = resolve_behavior(ctx, *syntax);
  } else {
    ctx.diags.error(d.behavior->span, "expected a behavior expression (a string) for 'behavior', got " + d.behavior->describe());
  }
  if (behavior && d.perturb && !apply_perturb(ctx, *d.perturb, *behavior)) behavior.reset();
  if (behavior && d.value_map) {
    int ref = map_ref(ctx, *d.value_map, MapKind::Value, "value_map");
    if (ref < 0) behavior.reset();
    else {
      Behavior m;
      m.op = Behavior::Op::Map;
      m.span = d.value_map->span;
      m.ref = ref;
      m.args.push_back(std::move(*behavior));
      behavior = std::move(m);
    }
  }
  if (d.color_map) d.layer.color_map = map_ref(ctx, *d.color_map, MapKind::Color, "color_map");
  if (behavior && d.layer.extend == 0)
    if (const Behavior* o = find_outside(*behavior)) {
      auto& diag = ctx.diags.error(o->span, "'outside' is the distance beyond the silhouette, and layer '" + d.layer.name +
                                                "' is not drawn there");
      Diagnostics::note(diag, item.span, "give the layer 'extend: WIDTH' (pixels at 1080 lines) to draw it beyond the silhouette");
      behavior.reset();
    }
  if (!behavior || ctx.diags.error_count() != errors) return;
  d.layer.behavior = std::move(*behavior);
  ctx.style.layers.push_back(std::move(d.layer));
}

}  // namespace

void resolve_layers(ResolveContext& ctx, const SNode& node) {
  if (!node.is_sequence()) {
    ctx.diags.error(node.span, "expected a list of layers for 'layers', got " + node.describe());
    return;
  }
  if (node.items.empty()) {
    ctx.diags.error(node.span, "'layers' is empty: a style needs at least one layer");
    return;
  }
  if (node.items.size() > kMaxLayers) {
    ctx.diags.error(node.span, "too many layers: " + std::to_string(node.items.size()) + " (at most " +
                                   std::to_string(kMaxLayers) + ")");
    return;
  }
  NameList names;
  for (size_t i = 0; i < node.items.size(); ++i) resolve_layer(ctx, node.items[i], i, names);
}

}  // namespace stylc
