#include <filesystem>

#include "image/image_file.h"
#include "resolve/named_entries.h"
#include "resolve/keys.h"
#include "resolve/sections.h"
#include "resolve/values.h"

namespace stylc {
namespace {

struct MapDraft {
  Map map;
  const SNode* stops = nullptr;
  const SNode* image = nullptr;
  const SNode* row = nullptr;
  const SNode* paint = nullptr;
  bool kind_known = false;
};

// A stop value or paint value: a number for value maps, a color for color maps.
std::optional<Color> read_map_value(ResolveContext& ctx, const SNode& node, MapDraft& d, const std::string& what) {
  const bool is_color = looks_like_color(node);
  if (!d.kind_known) {
    d.map.kind = is_color ? MapKind::Color : MapKind::Value;
    d.kind_known = true;
  } else if (is_color != (d.map.kind == MapKind::Color)) {
    auto& diag = ctx.diags.error(node.span, what + " is " + (is_color ? "a color" : "a number") + ", but map '" +
                                                d.map.name + "' is a " + (d.map.kind == MapKind::Color ? "color" : "value") + " map");
    Diagnostics::note(diag, d.map.span, "all stops and paint values of one map have the same kind");
    return std::nullopt;
  }
  if (is_color) return read_color(ctx, node, what);
  auto v = read_number(ctx, node, what, Range{0, 1});
  if (!v) return std::nullopt;
  return Color{*v, *v, *v, 1};
}

void read_stops(ResolveContext& ctx, const SNode& node, MapDraft& d) {
  if (!node.is_sequence() || node.items.empty()) {
    ctx.diags.error(node.span, "expected a non-empty list of [position, value] stops for map '" + d.map.name + "', got " +
                                   node.describe());
    return;
  }
  if (node.items.size() > kMaxStops) {
    ctx.diags.error(node.span, "too many stops: at most " + std::to_string(kMaxStops));
    return;
  }
  double last = 0;
  for (const SNode& item : node.items) {
    if (!item.is_sequence() || item.items.size() != 2) {
      ctx.diags.error(item.span, "a stop is [position, value], got " +
                                     (item.is_sequence() ? "a list of " + std::to_string(item.items.size()) : item.describe()));
      continue;
    }
    auto pos = read_number(ctx, item.items[0], "stop position", Range{0, 1});
    auto value = read_map_value(ctx, item.items[1], d, "stop value");
    if (!pos || !value) continue;
    if (!d.map.stops.empty() && *pos < last) {
      auto& diag = ctx.diags.error(item.items[0].span, "stop positions must not decrease: " + format_number(*pos) +
                                                           " comes after " + format_number(last));
      Diagnostics::note(diag, d.map.stops.back().span, "previous stop here");
      continue;
    }
    last = *pos;
    d.map.stops.push_back(MapStop{*pos, *value, item.span});
  }
}

bool read_range(ResolveContext& ctx, const SNode& v, PaintOp& op) {
  if (!v.is_sequence() || v.items.size() != 2) {
    ctx.diags.error(v.span, "expected [a, b] for a paint range, got " + v.describe());
    return false;
  }
  auto a = read_number(ctx, v.items[0], "range start", Range{0, 1});
  auto b = read_number(ctx, v.items[1], "range end", Range{0, 1});
  if (!a || !b) return false;
  if (*a > *b) {
    ctx.diags.error(v.span, "a paint range [a, b] needs a <= b, got [" + format_number(*a) + ", " + format_number(*b) + "]");
    return false;
  }
  op.from_param = *a;
  op.to_param = *b;
  return true;
}

struct PaintDraft {
  PaintOp op;
  MapDraft* map;
};

const KeyRule<PaintDraft> kFlatKeys[] = {
    {"tool", true, [](ResolveContext&, const SNode&, PaintDraft&) {}},
    {"range", true, [](ResolveContext& ctx, const SNode& v, PaintDraft& p) { read_range(ctx, v, p.op); }},
    {"value", true,
     [](ResolveContext& ctx, const SNode& v, PaintDraft& p) {
       if (auto c = read_map_value(ctx, v, *p.map, "flat value")) p.op.value = *c;
     }},
};
const KeyRule<PaintDraft> kGradientKeys[] = {
    {"tool", true, [](ResolveContext&, const SNode&, PaintDraft&) {}},
    {"range", true, [](ResolveContext& ctx, const SNode& v, PaintDraft& p) { read_range(ctx, v, p.op); }},
    {"from", true,
     [](ResolveContext& ctx, const SNode& v, PaintDraft& p) {
       if (auto c = read_map_value(ctx, v, *p.map, "gradient 'from'")) p.op.from = *c;
     }},
    {"to", true,
     [](ResolveContext& ctx, const SNode& v, PaintDraft& p) {
       if (auto c = read_map_value(ctx, v, *p.map, "gradient 'to'")) p.op.to = *c;
     }},
};
const KeyRule<PaintDraft> kBlurKeys[] = {
    {"tool", true, [](ResolveContext&, const SNode&, PaintDraft&) {}},
    {"range", true, [](ResolveContext& ctx, const SNode& v, PaintDraft& p) { read_range(ctx, v, p.op); }},
    {"sigma", true,
     [](ResolveContext& ctx, const SNode& v, PaintDraft& p) {
       if (auto s = read_number(ctx, v, "blur sigma", Range{0, 1, true})) p.op.sigma = *s;
     }},
};

void read_paint(ResolveContext& ctx, const SNode& node, MapDraft& d) {
  if (!node.is_sequence()) {
    ctx.diags.error(node.span, "expected a list of paint operations for map '" + d.map.name + "', got " + node.describe());
    return;
  }
  if (node.items.size() > kMaxPaintOps) {
    ctx.diags.error(node.span, "too many paint operations: at most " + std::to_string(kMaxPaintOps));
    return;
  }
  for (const SNode& item : node.items) {
    if (!item.is_map()) {
      ctx.diags.error(item.span, "expected a paint operation { tool: ..., range: [a, b], ... }, got " + item.describe());
      continue;
    }
    const SNode* tool = find_key(item, "tool");
    if (!tool) {
      ctx.diags.error(item.span, "paint operation is missing the required key 'tool' (flat, gradient or blur)");
      continue;
    }
    auto t = read_enum(ctx, *tool, "paint tool", {"flat", "gradient", "blur"});
    if (!t) continue;
    PaintDraft p{PaintOp{}, &d};
    p.op.tool = static_cast<PaintOp::Tool>(*t);
    p.op.span = item.span;
    const std::string what = "'" + tool->scalar + "' paint operation";
    bool ok = false;
    switch (p.op.tool) {
      case PaintOp::Tool::Flat: ok = process_keys<PaintDraft>(ctx, item, what, kFlatKeys, p); break;
      case PaintOp::Tool::Gradient: ok = process_keys<PaintDraft>(ctx, item, what, kGradientKeys, p); break;
      case PaintOp::Tool::Blur: ok = process_keys<PaintDraft>(ctx, item, what, kBlurKeys, p); break;
    }
    if (ok) d.map.paint.push_back(p.op);
  }
}

const KeyRule<MapDraft> kMapKeys[] = {
    {"stops", false, [](ResolveContext&, const SNode& v, MapDraft& d) { d.stops = &v; }},
    {"image", false, [](ResolveContext&, const SNode& v, MapDraft& d) { d.image = &v; }},
    {"row", false, [](ResolveContext&, const SNode& v, MapDraft& d) { d.row = &v; }},
    {"paint", false, [](ResolveContext&, const SNode& v, MapDraft& d) { d.paint = &v; }},
    {"interpolation", false,
     [](ResolveContext& ctx, const SNode& v, MapDraft& d) {
       if (auto i = read_enum(ctx, v, "interpolation", {"linear", "smooth", "constant"}))
         d.map.interpolation = static_cast<Interpolation>(*i);
     }},
    {"resolution", false,
     [](ResolveContext& ctx, const SNode& v, MapDraft& d) {
       if (auto r = read_integer(ctx, v, "map resolution", 2, kMaxMapResolution)) {
         d.map.resolution = static_cast<int>(*r);
         d.map.resolution_set = true;
       }
     }},
};

void read_image(ResolveContext& ctx, MapDraft& d) {
  auto path = read_string(ctx, *d.image, "'image'");
  if (!path) return;
  if (d.row) {
    if (auto r = read_integer(ctx, *d.row, "image row", 0, kMaxImageWidth - 1)) d.map.row = static_cast<int>(*r);
  }
  d.map.image = *path;
  d.map.image_span = d.image->span;
  std::filesystem::path p(*path);
  d.map.image_path = p.is_absolute() ? p.string() : (std::filesystem::path(ctx.style_dir) / p).lexically_normal().string();
  if (ctx.images) ctx.images->emplace_back(d.map.image_path, d.map.image_span);
  std::string error;
  auto info = probe_image(d.map.image_path, error);
  if (!info) {
    ctx.diags.error(d.image->span, "cannot read image '" + *path + "' for map '" + d.map.name + "': " + error);
    return;
  }
  if (info->width < 2 || info->width > kMaxImageWidth) {
    ctx.diags.error(d.image->span, "image '" + *path + "' is " + std::to_string(info->width) +
                                       " pixels wide; a map image is 2 to " + std::to_string(kMaxImageWidth) + " wide");
    return;
  }
  if (d.map.row >= info->height) {
    ctx.diags.error(d.row->span, "row " + std::to_string(d.map.row) + " is outside image '" + *path + "' (height " +
                                     std::to_string(info->height) + ")");
    return;
  }
  if (info->channels == 1) d.map.kind = MapKind::Value;
  else if (info->channels == 3 || info->channels == 4) d.map.kind = MapKind::Color;
  else {
    ctx.diags.error(d.image->span, "image '" + *path + "' has " + std::to_string(info->channels) +
                                       " channels; a map image has 1 (value map), 3 or 4 (color map)");
    return;
  }
  d.kind_known = true;
  if (!d.map.resolution_set) d.map.resolution = info->width;
}

}  // namespace

void resolve_maps(ResolveContext& ctx, const SNode& node) {
  for_each_named_entry(ctx, node, "maps", "map", kMaxMaps, ctx.style.maps, [&](const SNode& key, const SNode& value) {
    MapDraft d;
    d.map.name = key.scalar;
    d.map.span = key.span;
    const std::string what = "map '" + key.scalar + "'";
    const size_t errors = ctx.diags.error_count();
    process_keys<MapDraft>(ctx, value, what, kMapKeys, d);
    if (!value.is_map()) return;
    if (d.stops && d.image) {
      ctx.diags.error(d.image->span, what + " gives both 'stops' and 'image'; use one");
    } else if (!d.stops && !d.image) {
      ctx.diags.error(value.span, what + " needs 'stops' or 'image'");
    } else if (d.stops) {
      if (d.row) ctx.diags.error(d.row->span, "'row' applies to image maps; " + what + " uses 'stops'");
      read_stops(ctx, *d.stops, d);
    } else {
      read_image(ctx, d);
    }
    if (d.paint) read_paint(ctx, *d.paint, d);
    if (ctx.diags.error_count() == errors) ctx.style.maps.push_back(std::move(d.map));
    else {
      // Keep the name so layers that use it do not also report "unknown map".
      d.map.stops.clear();
      d.map.paint.clear();
      d.map.stops.push_back(MapStop{0, Color{0, 0, 0, 1}, key.span});
      d.map.image.clear();
      d.map.broken = true;
      ctx.style.maps.push_back(std::move(d.map));
    }
  });
}

}  // namespace stylc
