#include "resolve/named_entries.h"
#include "resolve/keys.h"
#include "resolve/sections.h"
#include "resolve/values.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

struct NoiseDraft {
  Noise noise;
  bool type_set = false;
  std::vector<const SNode*> gradient_only;  // octaves, lacunarity, gain
  const SNode* regularity = nullptr;
  const SNode* lacunarity = nullptr;
  const SNode* space = nullptr;
};

const KeyRule<Lic> kLicKeys[] = {
    {"field", false,
     [](ResolveContext& ctx, const SNode& v, Lic& l) {
       if (auto i = read_enum(ctx, v, "lic field", {"gradient", "tangent"})) l.field = static_cast<Lic::Field>(*i);
     }},
    {"rotate", false,
     [](ResolveContext& ctx, const SNode& v, Lic& l) {
       auto r = read_integer(ctx, v, "lic rotate", -360, 360);
       if (!r) return;
       if (*r != 0 && *r != 90) {
         ctx.diags.error(v.span, "lic rotate must be 0 or 90, got " + std::to_string(*r));
         return;
       }
       l.rotate = static_cast<int>(*r);
     }},
    {"length", false,
     [](ResolveContext& ctx, const SNode& v, Lic& l) {
       if (auto x = read_number(ctx, v, "lic length", Range{0, 256, true})) l.length = *x;
     }},
    {"steps", false,
     [](ResolveContext& ctx, const SNode& v, Lic& l) {
       if (auto x = read_integer(ctx, v, "lic steps", 1, 64))
         l.steps = static_cast<int>(*x) - (mutant("resolve-lic-steps-off-by-one") && *x > 1 ? 1 : 0);
     }},
};

const KeyRule<NoiseDraft> kNoiseKeys[] = {
    {"type", true,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       if (auto i = read_enum(ctx, v, "noise type", {"gradient", "cellular"})) {
         d.noise.type = static_cast<Noise::Type>(*i);
         d.type_set = true;
       }
     }},
    {"frequency", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       if (auto x = read_number(ctx, v, "noise frequency", Range{0, 1e6, true})) d.noise.frequency = *x;
     }},
    {"octaves", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       d.gradient_only.push_back(&v);
       if (auto x = read_integer(ctx, v, "noise octaves", 1, 16))
         d.noise.octaves = static_cast<int>(*x) - (mutant("resolve-noise-drops-octave") && *x > 1 ? 1 : 0);
     }},
    {"lacunarity", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       d.gradient_only.push_back(&v);
       d.lacunarity = &v;
       if (auto x = read_number(ctx, v, "noise lacunarity", Range{1, 16})) d.noise.lacunarity = *x;
     }},
    {"gain", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       d.gradient_only.push_back(&v);
       if (auto x = read_number(ctx, v, "noise gain", Range{0, 1})) d.noise.gain = *x;
     }},
    {"amplitude", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       if (auto x = read_number(ctx, v, "noise amplitude", Range{0, 16})) d.noise.amplitude = *x;
     }},
    {"regularity", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       d.regularity = &v;
       if (auto x = read_number(ctx, v, "noise regularity", Range{0, 1})) d.noise.regularity = *x;
     }},
    {"space", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       d.space = &v;
       if (auto i = read_enum(ctx, v, "noise space", {"object", "model", "screen"}))
         d.noise.space = static_cast<Noise::Space>(*i);
     }},
    {"seed", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       if (auto x = read_integer(ctx, v, "noise seed", -2147483648LL, 2147483647LL)) d.noise.seed = static_cast<int>(*x);
     }},
    {"lic", false,
     [](ResolveContext& ctx, const SNode& v, NoiseDraft& d) {
       Lic lic;
       lic.span = v.span;
       if (process_keys<Lic>(ctx, v, "'lic'", kLicKeys, lic)) d.noise.lic = lic;
     }},
};

// space: screen blends gradient octaves half an octave apart by the pixel's zoom (docs/noise.md).
void check_screen_space(ResolveContext& ctx, const NoiseDraft& d) {
  const std::string name = "noise '" + d.noise.name + "'";
  if (d.type_set && d.noise.type == Noise::Type::Cellular)
    ctx.diags.error(d.space->span,
                    "space: screen needs a gradient noise; cellular " + name + " has no zoom-coherent form");
  if (d.noise.lic)
    ctx.diags.error(d.noise.lic->span,
                    "'lic' cannot smear " + name + " in space: screen (the LIC pre-pass has no depth to zoom by)");
  if (d.lacunarity && d.noise.type == Noise::Type::Gradient)
    ctx.diags.warning(d.lacunarity->span,
                      "'lacunarity' has no effect on " + name + " in space: screen (its levels are half an octave apart)");
}

}  // namespace

void resolve_noise(ResolveContext& ctx, const SNode& node) {
  for_each_named_entry(ctx, node, "noise", "noise", kMaxNoises, ctx.style.noises, [&](const SNode& key, const SNode& value) {
    NoiseDraft d;
    d.noise.name = key.scalar;
    d.noise.span = key.span;
    process_keys<NoiseDraft>(ctx, value, "noise '" + key.scalar + "'", kNoiseKeys, d);
    // Keys of the other noise type change nothing; say so rather than silently ignore them.
    if (d.type_set && d.noise.type == Noise::Type::Cellular)
      for (const SNode* v : d.gradient_only)
        ctx.diags.warning(v->span, "this key has no effect on cellular noise '" + d.noise.name + "'");
    if (d.type_set && d.noise.type == Noise::Type::Gradient && d.regularity)
      ctx.diags.warning(d.regularity->span, "'regularity' has no effect on gradient noise '" + d.noise.name + "'");
    if (d.noise.space == Noise::Space::Screen) check_screen_space(ctx, d);
    ctx.style.noises.push_back(std::move(d.noise));
  });
}

}  // namespace stylc
