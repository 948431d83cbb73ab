#include "emit/lic_writer.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "emit/glsl_writer.h"
#include "stylc/lic.h"
#include "mutants/mutants.h"

namespace stylc {

namespace {

bool binds(const ResourcePlan& resources, const std::string& glsl_name) {
  for (const Binding& b : resources.bindings)
    if (b.glsl_name == glsl_name) return true;
  return false;
}

std::string guide_text(int guide_channel) {
  return "the screen gradient of its guide (pre-pass channel " + std::to_string(guide_channel) + ")";
}

}  // namespace

std::string write_lic_glsl(const LicInput& in) {
  const Noise& noise = in.module.noises[in.pass.noise];
  const Lic& lic = *noise.lic;
  const bool tangent = lic.field == Lic::Field::Tangent;
  const bool half = in.module.quality.lic_resolution == Quality::LicResolution::Half;
  std::string declarations = sampler_declarations(in.resources);
  // The snippet reads a guide sampler by name; a tangent pass or one reading a field has none.
  if (!binds(in.resources, "stylc_lic_guide")) declarations += "#define stylc_lic_guide stylc_lic_noise\n";
  const std::string noise_channel = std::to_string(in.pass.noise_channel % 4);
  const std::string rotate = lic.rotate == 90 ? "true" : "false";
  const std::string steps = std::to_string(lic_steps(lic, in.module.quality) - (mutant("emit-lic-step-off-by-one") ? 1 : 0));
  std::string field_text = tangent ? std::string("along the projected tangents") : "along " + guide_text(in.pass.guide_channel);
  if (lic.rotate) field_text += ", turned 90 degrees";
  std::string filter;
  if (in.pass.field >= 0) {
    field_text += ", read from field pass field" + std::to_string(in.pass.field) + " at half resolution";
    filter = "stylc_lic_along(px, size, " + noise_channel + ", texelFetch(stylc_field, stylc_half_texel(px, size.y), 0), " + rotate +
             ", half_length, " + steps + ")";
  } else {
    filter = "stylc_lic(px, size, " + noise_channel + ", " +
             std::to_string(in.pass.guide_channel >= 0 ? in.pass.guide_channel % 4 : 0) + ", " +
             (tangent ? "STYLC_LIC_FIELD_TANGENT, texelFetch(g_tangent, px, 0).xyz" : "STYLC_LIC_FIELD_GRADIENT, vec3(0.0)") +
             ", " + rotate + ", half_length, " + steps + ")";
  }
  return render(in.templates.file("lic_pass.glsl"),
                {{"version", STYLC_VERSION},
                 {"source", comment_text(in.source_name)},
                 {"style", comment_text(in.module.name)},
                 {"noise", comment_text(noise.name)},
                 {"field_text", field_text},
                 {"declarations", declarations},
                 {"functions", in.templates.functions(half || in.pass.field >= 0 ? std::set<std::string>{"lic", "half_rows"}
                                                                                  : std::set<std::string>{"lic"})},
                 {"noise_channel", noise_channel},
                 {"length", glsl_float(lic.length)},
                 {"filter", filter},
                 {"px", half ? "stylc_half_sample(ivec2(gl_FragCoord.xy), textureSize(g_normal, 0).y)" : "ivec2(gl_FragCoord.xy)"},
                 {"key", half ? "texelFetch(stylc_lic_noise, px, 0).r" : "0.0"},
                 {"resolution_text", half ? ";\n// at half resolution: texel h holds the filter at pixel 2h in .r and its surface key in .g"
                                          : ""}});
}

std::string write_field_glsl(const FieldInput& in) {
  const bool tangent = in.field.guide_channel < 0;
  std::string declarations = sampler_declarations(in.resources);
  // lic.glsl names a noise and a guide sampler; a field pass reads only what its field needs,
  // and the snippet's other names stand for a bound one (never read).
  if (tangent) declarations += "#define stylc_lic_guide g_normal\n";
  declarations += "#define stylc_lic_noise stylc_lic_guide\n";
  return render(in.templates.file("field_pass.glsl"),
                {{"version", STYLC_VERSION},
                 {"source", comment_text(in.source_name)},
                 {"style", comment_text(in.module.name)},
                 {"field_text", tangent ? std::string("the projected tangents") : guide_text(in.field.guide_channel)},
                 {"declarations", declarations},
                 {"functions", in.templates.functions({"lic", "half_rows"})},
                 {"guide_channel", std::to_string(tangent ? 0 : in.field.guide_channel % 4)},
                 {"field", tangent ? "STYLC_LIC_FIELD_TANGENT" : "STYLC_LIC_FIELD_GRADIENT"},
                 {"tangent", tangent ? "texelFetch(g_tangent, px, 0).xyz" : "vec3(0.0)"}});
}

}  // namespace stylc
