#include "emit/surface_writer.h"

#include "emit/glsl_writer.h"

namespace stylc {

std::string write_surface_glsl(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                               const TemplateLibrary& templates) {
  const std::string varyings = varying_declarations(pass.varyings);
  std::string outputs, body, channels;
  bool normalizes = false;
  for (size_t i = 0; i < pass.channels.size(); ++i) {
    const GBuffer g = pass.channels[i];
    const bool scalar = g == GBuffer::Depth || g == GBuffer::BackDepth || g == GBuffer::MeanCurvature;
    normalizes = normalizes || g == GBuffer::Normal || g == GBuffer::Tangent;
    outputs += "layout(location = " + std::to_string(i) + ") out " + (scalar ? "float" : "vec4") + " out_" + gbuffer_name(g) +
               ";  // " + gbuffer_format(g) + "\n";
    body += "  " + templates.node(std::string("surface_") + gbuffer_name(g)) + "\n";
    channels += std::string(channels.empty() ? "" : ", ") + gbuffer_name(g);
  }
  return render(templates.file("surface_pass.glsl"),
                {{"version", STYLC_VERSION},
                 {"source", comment_text(source_name)},
                 {"style", comment_text(m.name)},
                 {"faces", pass.back_faces ? "front faces culled, keeping the farthest back face (depth cleared to 0, "
                                             "compare greater)"
                                           : "back faces culled, keeping the nearest front face (depth test less)"},
                 {"channels", channels},
                 {"varyings", varyings},
                 {"outputs", outputs},
                 {"functions", normalizes ? templates.functions({"safe_normalize"}, {}, {}) : std::string()},
                 {"body", body}});
}

}  // namespace stylc
