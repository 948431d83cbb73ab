#include <array>
#include <utility>

#include "reader/yaml_reader.h"
#include "resolve/keys.h"
#include "resolve/resolver.h"
#include "resolve/sections.h"
#include "resolve/values.h"

namespace stylc {
namespace {

using Q = Quality;

// The names of each knob's values, in enum order (read here, printed by quality_settings()).
const std::vector<std::string> kAtlasFormats = {"unorm8", "unorm16", "float32"};
const std::vector<std::string> kAcosModes = {"exact", "approx", "builtin"};
const std::vector<std::string> kPrecisions = {"high", "medium"};
const std::vector<std::string> kLicFields = {"full", "half"};
const std::vector<std::string> kLicResolutions = {"full", "half"};
const std::vector<std::string> kMapFilters = {"auto", "nearest", "linear"};
const std::vector<std::string> kCurvatureMappings = {"exact", "rational"};
const std::vector<std::string> kCurvatureStencils = {"cross", "box"};
const std::vector<std::string> kNoiseSubpixel = {"keep", "drop"};
const std::vector<std::string> kCurvatureEstimators = {"stencil", "derivatives", "mesh"};
const std::vector<std::string> kDistancePasses = {"jfa", "jfa+1", "1+jfa"};
const std::vector<std::string> kDistanceResolutions = {"full", "half"};
const std::vector<std::string> kShadowFilters = {"none", "pcf3", "pcf5"};

const KeyRule<Quality> kQualityKeys[] = {
    {"map_resolution", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_integer(ctx, v, "quality.map_resolution", 16, 4096)) q.map_resolution = static_cast<int>(*x);
     }},
    {"atlas_format", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "atlas format", kAtlasFormats))
         q.atlas_format = static_cast<Q::AtlasFormat>(*i);
     }},
    {"acos", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "acos mode", kAcosModes)) q.acos = static_cast<Q::Acos>(*i);
     }},
    {"acos_degree", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_integer(ctx, v, "quality.acos_degree", 1, 7)) q.acos_degree = static_cast<int>(*x);
     }},
    {"precision", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "precision", kPrecisions)) q.precision = static_cast<Q::Precision>(*i);
     }},
    {"noise_octaves_max", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_integer(ctx, v, "quality.noise_octaves_max", 1, 16)) q.noise_octaves_max = static_cast<int>(*x);
     }},
    {"lic_steps_scale", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_number(ctx, v, "quality.lic_steps_scale", Range{0, 4, true})) q.lic_steps_scale = *x;
     }},
    {"lic_field", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "lic field resolution", kLicFields)) q.lic_field = static_cast<Q::LicField>(*i);
     }},
    {"lic_resolution", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "lic resolution", kLicResolutions)) q.lic_resolution = static_cast<Q::LicResolution>(*i);
     }},
    {"map_filter", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "map filter", kMapFilters))
         q.map_filter = static_cast<Q::MapFilter>(*i);
     }},
    {"curvature_mapping", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "curvature mapping", kCurvatureMappings))
         q.curvature_mapping = static_cast<Q::CurvatureMapping>(*i);
     }},
    {"curvature_stencil", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "curvature stencil", kCurvatureStencils))
         q.curvature_stencil = static_cast<Q::CurvatureStencil>(*i);
     }},
    {"curvature_width", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_integer(ctx, v, "quality.curvature_width", 1, 2)) q.curvature_width = static_cast<int>(*x);
     }},
    {"curvature_estimator", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "curvature estimator", kCurvatureEstimators))
         q.curvature_estimator = static_cast<Q::CurvatureEstimator>(*i);
     }},
    {"noise_subpixel", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "noise_subpixel mode", kNoiseSubpixel))
         q.noise_subpixel = static_cast<Q::NoiseSubpixel>(*i);
     }},
    {"distance_max", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_number(ctx, v, "quality.distance_max", Range{1, 1080})) q.distance_max = *x;
     }},
    {"distance_passes", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "distance passes", kDistancePasses)) q.distance_passes = static_cast<Q::DistancePasses>(*i);
     }},
    {"distance_resolution", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "distance resolution", kDistanceResolutions))
         q.distance_resolution = static_cast<Q::DistanceResolution>(*i);
     }},
    {"shadow_resolution", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_integer(ctx, v, "quality.shadow_resolution", 64, 8192)) q.shadow_resolution = static_cast<int>(*x);
     }},
    {"shadow_bias", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_number(ctx, v, "quality.shadow_bias", Range{0, 16})) q.shadow_bias = *x;
     }},
    {"shadow_filter", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto i = read_enum(ctx, v, "shadow filter", kShadowFilters)) q.shadow_filter = static_cast<Q::ShadowFilter>(*i);
     }},
    // stylrun's kMaxSurfaceScale (runtime/include/stylrun/mesh_smoothing.h).
    {"surface_scale", false,
     [](ResolveContext& ctx, const SNode& v, Q& q) {
       if (auto x = read_number(ctx, v, "quality.surface_scale", Range{0, 1})) q.surface_scale = *x;
     }},
};

// One key rule per row of the param table, each reading into its own slot.
template <size_t I>
void read_param(ResolveContext& ctx, const SNode& v, std::vector<Param>& params) {
  const ParamInfo& info = kParamTable[I];
  if (auto x = read_number(ctx, v, std::string("params.") + info.name, Range{info.lo, info.hi, info.lo_open}))
    params[I] = Param{*x, v.span};
}

template <size_t... I>
constexpr std::array<KeyRule<std::vector<Param>>, kParamCount> param_rules(std::index_sequence<I...>) {
  return {KeyRule<std::vector<Param>>{kParamTable[I].name, false, &read_param<I>}...};
}

constexpr auto kParamKeys = param_rules(std::make_index_sequence<kParamCount>());

}  // namespace

void resolve_quality(ResolveContext& ctx, const SNode& node) {
  process_keys<Quality>(ctx, node, "'quality'", kQualityKeys, ctx.style.quality);
}

bool apply_quality_setting(const std::string& setting, Quality& quality, std::string& error) {
  const size_t eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = "expected KEY=VALUE, got '" + setting + "'";
    return false;
  }
  // The setting as the one-entry quality section it stands for, through the same key rules, so
  // the command line and the file accept exactly the same names and values.
  const Source source("--quality", setting.substr(0, eq) + ": " + setting.substr(eq + 1));
  Diagnostics diags;
  std::optional<SNode> root = read_yaml(source, diags);
  ResolveContext ctx{source, diags, "", {}};
  ctx.style.quality = quality;
  if (root) resolve_quality(ctx, *root);
  if (diags.has_errors()) {
    const Diagnostic& d = diags.all().front();
    error = "--quality " + setting + ": " + d.message;
    for (const Diagnostic& n : d.notes) error += " (" + n.message + ")";
    return false;
  }
  quality = ctx.style.quality;
  return true;
}

std::vector<std::string> quality_settings(const Quality& q) {
  const Quality d;
  std::vector<std::string> out;
  auto number = [&](const char* key, double v, double dv) {
    if (v != dv) out.push_back(std::string(key) + "=" + format_number(v));
  };
  auto choice = [&](const char* key, auto v, auto dv, const std::vector<std::string>& names) {
    if (v != dv) out.push_back(std::string(key) + "=" + names[static_cast<size_t>(v)]);
  };
  number("map_resolution", q.map_resolution, d.map_resolution);
  choice("atlas_format", q.atlas_format, d.atlas_format, kAtlasFormats);
  choice("acos", q.acos, d.acos, kAcosModes);
  number("acos_degree", q.acos_degree, d.acos_degree);
  choice("precision", q.precision, d.precision, kPrecisions);
  number("noise_octaves_max", q.noise_octaves_max, d.noise_octaves_max);
  number("lic_steps_scale", q.lic_steps_scale, d.lic_steps_scale);
  choice("lic_field", q.lic_field, d.lic_field, kLicFields);
  choice("lic_resolution", q.lic_resolution, d.lic_resolution, kLicResolutions);
  choice("map_filter", q.map_filter, d.map_filter, kMapFilters);
  choice("curvature_mapping", q.curvature_mapping, d.curvature_mapping, kCurvatureMappings);
  choice("curvature_stencil", q.curvature_stencil, d.curvature_stencil, kCurvatureStencils);
  number("curvature_width", q.curvature_width, d.curvature_width);
  choice("curvature_estimator", q.curvature_estimator, d.curvature_estimator, kCurvatureEstimators);
  choice("noise_subpixel", q.noise_subpixel, d.noise_subpixel, kNoiseSubpixel);
  number("distance_max", q.distance_max, d.distance_max);
  choice("distance_passes", q.distance_passes, d.distance_passes, kDistancePasses);
  choice("distance_resolution", q.distance_resolution, d.distance_resolution, kDistanceResolutions);
  number("shadow_resolution", q.shadow_resolution, d.shadow_resolution);
  number("shadow_bias", q.shadow_bias, d.shadow_bias);
  choice("shadow_filter", q.shadow_filter, d.shadow_filter, kShadowFilters);
  number("surface_scale", q.surface_scale, d.surface_scale);
  return out;
}

void resolve_params(ResolveContext& ctx, const SNode& node) {
  process_keys<std::vector<Param>>(ctx, node, "'params'", kParamKeys, ctx.style.params);
}

}  // namespace stylc
