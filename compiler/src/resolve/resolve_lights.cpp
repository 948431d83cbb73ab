#include <cmath>
#include <numbers>

#include "resolve/named_entries.h"
#include "resolve/keys.h"
#include "resolve/sections.h"
#include "resolve/values.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

struct LightDraft {
  Light light;
  const SNode* azimuth = nullptr;
  const SNode* elevation = nullptr;
  const SNode* direction = nullptr;
};

const KeyRule<LightDraft> kLightKeys[] = {
    {"azimuth", false, [](ResolveContext&, const SNode& v, LightDraft& d) { d.azimuth = &v; }},
    {"elevation", false, [](ResolveContext&, const SNode& v, LightDraft& d) { d.elevation = &v; }},
    {"direction", false, [](ResolveContext&, const SNode& v, LightDraft& d) { d.direction = &v; }},
    {"intensity", false,
     [](ResolveContext& ctx, const SNode& v, LightDraft& d) {
       if (auto x = read_number(ctx, v, "light intensity", Range{0, 1e6})) d.light.intensity = *x;
     }},
};

void resolve_direction(ResolveContext& ctx, const SNode& node, LightDraft& d) {
  const std::string what = "light '" + d.light.name + "'";
  if (d.direction && (d.azimuth || d.elevation)) {
    ctx.diags.error(d.direction->span, what + " gives both 'direction' and 'azimuth'/'elevation'; use one");
    return;
  }
  if (d.direction) {
    const SNode& v = *d.direction;
    if (!v.is_sequence() || v.items.size() != 3) {
      ctx.diags.error(v.span, "expected a list of 3 numbers [x, y, z] for the direction of " + what + ", got " +
                                  (v.is_sequence() ? "a list of " + std::to_string(v.items.size()) : v.describe()));
      return;
    }
    std::array<double, 3> dir{};
    for (int i = 0; i < 3; ++i) {
      auto x = read_number(ctx, v.items[i], "direction component", Range{-1e6, 1e6});
      if (!x) return;
      dir[i] = *x;
    }
    double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (!(len > 1e-9)) {
      ctx.diags.error(v.span, "the direction of " + what + " must not be the zero vector");
      return;
    }
    for (int i = 0; i < 3; ++i) d.light.direction[i] = dir[i] / len;
    return;
  }
  if (!d.azimuth || !d.elevation) {
    auto& diag = ctx.diags.error(node.span, what + " needs " +
                                                std::string(d.azimuth ? "'elevation'" : d.elevation ? "'azimuth'" : "'azimuth' and 'elevation', or 'direction'"));
    Diagnostics::note(diag, node.span, "a light is { azimuth: DEG, elevation: DEG } or { direction: [x, y, z] }");
    return;
  }
  auto az = read_number(ctx, *d.azimuth, "azimuth", Range{-3600, 3600});
  auto el = read_number(ctx, *d.elevation, "elevation", Range{-90, 90});
  if (!az || !el) return;
  // Azimuth turns about +Y from +Z toward +X; elevation is the angle above the XZ plane.
  const double a = *az * std::numbers::pi / 180, e = (mutant("resolve-flips-elevation") ? -*el : *el) * std::numbers::pi / 180;
  d.light.direction = {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

}  // namespace

void resolve_lights(ResolveContext& ctx, const SNode& node) {
  for_each_named_entry(ctx, node, "lights", "light", kMaxLights, ctx.style.lights, [&](const SNode& key, const SNode& value) {
    LightDraft draft;
    draft.light.name = key.scalar;
    draft.light.span = key.span;
    if (!process_keys<LightDraft>(ctx, value, "light '" + key.scalar + "'", kLightKeys, draft)) return;
    resolve_direction(ctx, value, draft);
    ctx.style.lights.push_back(std::move(draft.light));
  });
  if (mutant("resolve-swaps-lights") && ctx.style.lights.size() >= 2)
    std::swap(ctx.style.lights[0].direction, ctx.style.lights[1].direction);
}

}  // namespace stylc
