// The outline of a style file for an editor (stylc/style_edit.h): its layers and maps as written,
// read from the syntax tree with the resolver's own value readers (so a colour or a boolean means
// here what it means to the compiler), whose complaints are dropped: the compile reports them.
#include <cstddef>

#include "reader/yaml_reader.h"
#include "resolve/context.h"
#include "resolve/values.h"
#include "stylc/diagnostics.h"
#include "stylc/source.h"
#include "stylc/style_edit.h"

namespace stylc {
namespace {

const SNode* entry(const SNode& map, const std::string& key) {
  if (!map.is_map()) return nullptr;
  for (const SEntry& e : map.entries)
    if (e.first.is_scalar() && e.first.scalar == key) return &e.second;
  return nullptr;
}

std::string text_of(const SNode* n, const std::string& fallback) { return n && n->is_scalar() ? n->scalar : fallback; }

OutlineStop stop_of(ResolveContext& ctx, const SNode& item) {
  OutlineStop s;
  if (!item.is_sequence() || item.items.size() != 2) return s;
  s.position = scalar_number(item.items[0]);
  const SNode& v = item.items[1];
  if (looks_like_color(v)) {
    s.color = true;
    if (auto c = read_color(ctx, v, "stop"))
      for (int i = 0; i < 4; ++i) s.value[i] = (*c)[i];
  } else {
    s.value[0] = scalar_number(v);
  }
  return s;
}

}  // namespace

std::optional<StyleOutline> outline_style(const std::string& text, std::string& error) {
  const Source src("style", text);
  Diagnostics diags;
  const auto root = read_yaml(src, diags);
  if (!root) {
    error = diags.all().empty() ? "the style does not parse" : diags.all().front().message;
    return std::nullopt;
  }
  Diagnostics ignored;
  ResolveContext ctx{src, ignored, "", {}};
  StyleOutline out;
  if (const SNode* layers = entry(*root, "layers"); layers && layers->is_sequence()) {
    for (size_t i = 0; i < layers->items.size(); ++i) {
      const SNode& l = layers->items[i];
      OutlineLayer layer;
      layer.name = text_of(entry(l, "name"), "layer" + std::to_string(i + 1));
      layer.blend = text_of(entry(l, "blend"), "normal");
      if (const SNode* o = entry(l, "opacity")) layer.opacity = scalar_number(*o);
      if (const SNode* e = entry(l, "enabled")) layer.enabled = read_bool(ctx, *e, "enabled");
      layer.color_map = text_of(entry(l, "color_map"), "");
      layer.value_map = text_of(entry(l, "value_map"), "");
      out.layers.push_back(std::move(layer));
    }
  }
  if (const SNode* maps = entry(*root, "maps"); maps && maps->is_map()) {
    for (const SEntry& e : maps->entries) {
      OutlineMap map;
      map.name = text_of(&e.first, "");
      map.interpolation = text_of(entry(e.second, "interpolation"), "linear");
      map.from_image = entry(e.second, "image") != nullptr;
      if (const SNode* stops = entry(e.second, "stops"); stops && stops->is_sequence())
        for (const SNode& item : stops->items) map.stops.push_back(stop_of(ctx, item));
      out.maps.push_back(std::move(map));
    }
  }
  return out;
}

}  // namespace stylc
