#include "emit/lic_writer.h"

#include <algorithm>
#include <cmath>

#include "emit/glsl_writer.h"

namespace stylc {

int lic_steps(const Lic& lic, const Quality& q) {
  return std::clamp(static_cast<int>(std::lround(lic.steps * q.lic_steps_scale)), 1, 64);
}

std::string write_lic_glsl(const LicInput& in) {
  const Noise& noise = in.style.noises[in.pass.noise];
  const Lic& lic = *noise.lic;
  const bool tangent = lic.field == Lic::Field::Tangent;
  std::string declarations;
  bool has_guide = false;
  for (const Binding& b : in.resources.bindings) {
    declarations += "layout(set = " + std::to_string(b.set) + ", binding = " + std::to_string(b.binding) +
                    ") uniform sampler2D " + b.glsl_name + ";\n";
    has_guide = has_guide || b.glsl_name == "stylc_lic_guide";
  }
  // The snippet reads a guide sampler by name; a tangent pass has none to give it.
  if (!has_guide) declarations += "#define stylc_lic_guide stylc_lic_noise\n";
  return render(in.templates.file("lic_pass.glsl"),
                {{"version", STYLC_VERSION},
                 {"source", in.source_name},
                 {"style", in.style.name},
                 {"noise", noise.name},
                 {"field_text", tangent ? std::string("along the projected tangents")
                                        : std::string("along the screen gradient of its guide (channel ") +
                                              std::to_string(in.pass.guide_channel) + ")" + (lic.rotate ? ", turned 90 degrees" : "")},
                 {"declarations", declarations},
                 {"functions", in.templates.functions({"lic"})},
                 {"noise_channel", std::to_string(in.pass.noise_channel % 4)},
                 {"guide_channel", std::to_string(in.pass.guide_channel >= 0 ? in.pass.guide_channel % 4 : 0)},
                 {"field", tangent ? "STYLC_LIC_FIELD_TANGENT" : "STYLC_LIC_FIELD_GRADIENT"},
                 {"tangent", tangent ? "texelFetch(g_tangent, px, 0).xyz" : "vec3(0.0)"},
                 {"rotate", lic.rotate == 90 ? "true" : "false"},
                 {"length", glsl_float(lic.length)},
                 {"steps", std::to_string(lic_steps(lic, in.style.quality))}});
}

}  // namespace stylc
