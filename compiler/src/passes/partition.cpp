#include "passes/partition.h"

#include "passes/screen_pass_kind.h"

namespace stylc {

int add_prepass_channel(PassLayout& layout, const PrepassChannel& c) {
  for (size_t i = 0; i < layout.channels.size(); ++i) {
    const PrepassChannel& e = layout.channels[i];
    if (e.kind == c.kind && (c.kind == PrepassChannel::Kind::Noise ? e.noise == c.noise : e.node == c.node))
      return static_cast<int>(i);
  }
  // Every attachment starts with the surface key (pass_layout.h).
  if (layout.channels.size() % 4 == 0) layout.channels.push_back({PrepassChannel::Kind::Surface, -1, 0});
  layout.channels.push_back(c);
  return static_cast<int>(layout.channels.size() - 1);
}

PassLayout partition(const ir::Module& m, const Requirements& style_pass, Diagnostics& diags) {
  PassLayout layout;
  for (const ScreenPassKind& kind : screen_pass_kinds()) kind.partition(m, style_pass, layout, diags);
  return layout;
}

}  // namespace stylc
