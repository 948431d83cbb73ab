#include "resolve/resolver.h"

#include <filesystem>

#include "resolve/keys.h"
#include "resolve/sections.h"
#include "resolve/values.h"

namespace stylc {

const char* blend_name(BlendMode m) {
  switch (m) {
    case BlendMode::Normal: return "normal";
    case BlendMode::Multiply: return "multiply";
    case BlendMode::Screen: return "screen";
    case BlendMode::Overlay: return "overlay";
    case BlendMode::Add: return "add";
  }
  return "?";
}

namespace {

// Top-level sections are collected first and resolved in dependency order below.
struct TopLevel {
  const SNode* version = nullptr;
  const SNode* name = nullptr;
  const SNode* description = nullptr;
  const SNode* lights = nullptr;
  const SNode* params = nullptr;
  const SNode* maps = nullptr;
  const SNode* noise = nullptr;
  const SNode* quality = nullptr;
  const SNode* layers = nullptr;
};

const KeyRule<TopLevel> kTopKeys[] = {
    {"stylc", true, [](ResolveContext&, const SNode& v, TopLevel& t) { t.version = &v; }},
    {"name", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.name = &v; }},
    {"description", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.description = &v; }},
    {"lights", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.lights = &v; }},
    {"params", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.params = &v; }},
    {"maps", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.maps = &v; }},
    {"noise", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.noise = &v; }},
    {"quality", false, [](ResolveContext&, const SNode& v, TopLevel& t) { t.quality = &v; }},
    {"layers", true, [](ResolveContext&, const SNode& v, TopLevel& t) { t.layers = &v; }},
};

void resolve_version(ResolveContext& ctx, const SNode& v) {
  auto version = read_number(ctx, v, "'stylc' (the format version)");
  if (version && *version != 1) {
    auto& d = ctx.diags.error(v.span, "unsupported style format version " + format_number(*version));
    Diagnostics::note(d, v.span, "this stylc reads format version 1: write 'stylc: 1'");
  }
}

}  // namespace

std::optional<Style> resolve_style(const Source& source, const SNode& root, const std::string& default_name,
                                   Diagnostics& diags, std::vector<std::pair<std::string, Span>>* images) {
  ResolveContext ctx{source, diags, std::filesystem::path(source.path()).parent_path().string(), Style{}, images};
  if (ctx.style_dir.empty()) ctx.style_dir = ".";
  TopLevel top;
  const size_t errors_before = diags.error_count();
  process_keys<TopLevel>(ctx, root, "the style", kTopKeys, top);
  if (top.version) resolve_version(ctx, *top.version);
  ctx.style.name = default_name;
  if (top.name) {
    if (auto n = read_name(ctx, *top.name, "'name'")) ctx.style.name = *n;
  }
  if (top.description) {
    if (auto d = read_string(ctx, *top.description, "'description'")) ctx.style.description = *d;
  }
  if (top.quality) resolve_quality(ctx, *top.quality);
  if (top.lights) resolve_lights(ctx, *top.lights);
  if (top.params) resolve_params(ctx, *top.params);
  if (top.maps) resolve_maps(ctx, *top.maps);
  if (top.noise) resolve_noise(ctx, *top.noise);
  for (auto& m : ctx.style.maps)
    if (!m.resolution_set && m.image.empty()) m.resolution = ctx.style.quality.map_resolution;
  if (top.layers) resolve_layers(ctx, *top.layers);
  if (diags.error_count() != errors_before) return std::nullopt;
  return std::move(ctx.style);
}

}  // namespace stylc
