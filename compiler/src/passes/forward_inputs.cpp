#include "passes/forward_inputs.h"

#include "analysis/requirements.h"
#include "passes/screen_pass_kind.h"

namespace stylc {

namespace {

bool stencil_curvature(const ir::Module& m, const Requirements& r) {
  return r.ops.count(ir::Op::Curvature) && m.quality.curvature_estimator == Quality::CurvatureEstimator::Stencil;
}

}  // namespace

std::set<GBuffer> material_images(const ir::Module& m, const Requirements& style) {
  std::set<GBuffer> images;
  if (stencil_curvature(m, style)) images.insert({GBuffer::Normal, GBuffer::Depth});
  if (style.needs & ir::kNeedBackDepth) images.insert(GBuffer::BackDepth);
  return images;
}

void check_forward(const ir::Module& m, const std::string& ruled_out_by, Diagnostics& diags) {
  for (const ir::Layer& l : m.layers) {
    if (l.extend > 0) {
      auto& d = diags.error(l.span, "layer '" + l.name + "' is drawn beyond the silhouette ('extend'), where a forward "
                                                         "material, drawn with the mesh, does not reach, which " +
                                        ruled_out_by + " rules out");
      Diagnostics::note(d, l.span, "compile the style deferred (--mode deferred, the default) to draw it there");
    }
  }
}

void check_without_prepasses(const ir::Module& m, const std::string& ruled_out_by, Diagnostics& diags) {
  const std::string which = ", which " + ruled_out_by + " rules out";
  for (const ir::Layer& l : m.layers) {
    const Requirements r = analyze_nodes(m, {l.behavior});
    const std::string layer = "layer '" + l.name + "'";
    if (stencil_curvature(m, r)) {
      auto& d = diags.error(l.span, layer + " reads curvature from neighbouring pixels: as a forward material it needs a "
                                            "normal+depth prepass" + which);
      Diagnostics::note(d, l.span,
                        "quality.curvature_estimator: derivatives approximates it from the normal's screen-space "
                        "derivatives, and mesh reads it from a per-vertex attribute, both without a prepass "
                        "(their error: docs/accuracy-vs-time.md)");
    }
    if (r.needs & ir::kNeedShadow) {
      auto& d = diags.error(l.span, layer + " reads shadow(L), a cast shadow: as a forward material it needs a shadow-map "
                                            "prepass drawn from the light" + which);
      Diagnostics::note(d, l.span, "compile the style deferred (--mode deferred, the default), or forward with its prepasses, to draw it");
    }
    if (r.needs & ir::kNeedBackDepth)
      diags.error(l.span, layer + " reads thickness, the depth of the farthest back face: as a forward material it needs a "
                                  "back-face prepass" + which);
    for (const ScreenPassKind& kind : screen_pass_kinds())
      if (kind.used_by(r)) diags.error(l.span, layer + " " + kind.without_prepass + which);
  }
}

}  // namespace stylc
