#include "emit/pass_writer.h"

#include "emit/glsl_writer.h"
#include "emit/lic_writer.h"
#include "emit/surface_writer.h"

namespace stylc {

std::string write_pass_glsl(const PassPlan& pass, const ir::Module& m, const Atlas* atlas, const std::string& source_name,
                            const TemplateLibrary& templates, Diagnostics& diags) {
  switch (pass.kind) {
    case PassPlan::Kind::Surface: return write_surface_glsl(pass, m, source_name, templates);
    case PassPlan::Kind::Prepass:
    case PassPlan::Kind::Style:
    case PassPlan::Kind::Material: {
      GlslInput in{m, *pass.evaluates, pass.resources, atlas, source_name, templates};
      in.prepass = pass.kind == PassPlan::Kind::Prepass;
      in.forward = pass.kind == PassPlan::Kind::Material;
      in.varyings = pass.varyings;
      return write_glsl(in, diags);
    }
    case PassPlan::Kind::Field:
      return write_field_glsl(FieldInput{m, m.passes.fields[pass.index], pass.resources, source_name, templates});
    case PassPlan::Kind::Lic:
      return write_lic_glsl(LicInput{m, m.passes.lics[pass.index], pass.resources, source_name, templates});
  }
  return {};
}

}  // namespace stylc
