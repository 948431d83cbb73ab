#include "emit/pass_writer.h"

#include "emit/glsl_writer.h"
#include "emit/shadow_writer.h"
#include "emit/surface_writer.h"
#include "passes/screen_pass_kind.h"

namespace stylc {

std::string write_pass_glsl(const PassArtifact& pass, const ir::Module& m, const PassRequirements& needs, const Atlas* atlas,
                            const std::string& source_name, const TemplateLibrary& templates, Diagnostics& diags) {
  if (pass.kind == "shadow") return write_shadow_glsl(pass, m, source_name, templates);
  if (pass.kind == "surface") return write_surface_glsl(pass, m, source_name, templates);
  if (const ScreenPassKind* kind = screen_pass_kind_of_role(pass.kind)) return kind->write(pass, m, source_name, templates);
  // The pre-pass and the style pass or material: the layers' expressions, evaluated.
  const bool prepass = pass.kind == "prepass";
  GlslInput in{m, prepass ? needs.prepass : needs.style, pass.resources, atlas, source_name, templates};
  in.prepass = prepass;
  in.forward = pass.kind == "material";
  in.varyings = pass.varyings;
  return write_glsl(in, diags);
}

}  // namespace stylc
