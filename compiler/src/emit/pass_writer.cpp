#include "emit/pass_writer.h"

#include "emit/glsl_writer.h"
#include "emit/lic_writer.h"
#include "emit/surface_writer.h"

namespace stylc {

std::string write_pass_glsl(const PassArtifact& pass, const ir::Module& m, const PassRequirements& needs, const Atlas* atlas,
                            const std::string& source_name, const TemplateLibrary& templates, Diagnostics& diags) {
  if (pass.kind == "surface") return write_surface_glsl(pass, m, source_name, templates);
  if (pass.kind == "field")
    return write_field_glsl(FieldInput{m, m.passes.fields[pass.index], pass.resources, source_name, templates});
  if (pass.kind == "lic") return write_lic_glsl(LicInput{m, m.passes.lics[pass.index], pass.resources, source_name, templates});
  // The pre-pass and the style pass or material: the layers' expressions, evaluated.
  const bool prepass = pass.kind == "prepass";
  GlslInput in{m, prepass ? needs.prepass : needs.style, pass.resources, atlas, source_name, templates};
  in.prepass = prepass;
  in.forward = pass.kind == "material";
  in.varyings = pass.varyings;
  return write_glsl(in, diags);
}

}  // namespace stylc
