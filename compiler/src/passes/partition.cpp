#include "passes/partition.h"

#include "analysis/requirements.h"
#include "stylc/diagnostics.h"

namespace stylc {

PassLayout partition(const ir::Module& m, const Requirements& style_pass, Diagnostics& diags) {
  PassLayout layout;
  auto channel = [&](PrepassChannel c) {
    for (size_t i = 0; i < layout.channels.size(); ++i) {
      const PrepassChannel& e = layout.channels[i];
      if (e.kind == c.kind && (c.kind == PrepassChannel::Kind::Noise ? e.noise == c.noise : e.node == c.node))
        return static_cast<int>(i);
    }
    // Every attachment starts with the surface key (pass_layout.h).
    if (layout.channels.size() % 4 == 0) layout.channels.push_back({PrepassChannel::Kind::Surface, -1, 0});
    layout.channels.push_back(c);
    return static_cast<int>(layout.channels.size() - 1);
  };
  auto field = [&](int guide_channel) {
    for (size_t i = 0; i < layout.fields.size(); ++i)
      if (layout.fields[i].guide_channel == guide_channel) return static_cast<int>(i);
    layout.fields.push_back(FieldPass{guide_channel});
    return static_cast<int>(layout.fields.size() - 1);
  };
  for (ir::NodeId id : style_pass.lics) {
    const ir::Node& n = m.nodes[id];
    LicPass pass;
    pass.node = id;
    pass.noise = n.ref;
    pass.noise_channel = channel({PrepassChannel::Kind::Noise, n.ref, 0});
    if (!n.args.empty()) {
      if (!analyze_nodes(m, {n.args[0]}).lics.empty()) {
        auto& d = diags.error(n.span, "the expression smeared noise '" + m.noises[n.ref].name +
                                          "' follows contains a smeared noise itself");
        Diagnostics::note(d, n.span, "a lic field: gradient needs a guide without lic; use field: tangent or plain noise there");
        continue;
      }
      pass.guide_channel = channel({PrepassChannel::Kind::Node, -1, n.args[0]});
    }
    if (m.quality.lic_field == Quality::LicField::Half) pass.field = field(pass.guide_channel);
    layout.lics.push_back(pass);
  }
  return layout;
}

}  // namespace stylc
