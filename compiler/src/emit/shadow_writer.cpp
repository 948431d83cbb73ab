#include "emit/shadow_writer.h"

#include "emit/glsl_writer.h"

namespace stylc {

std::string write_shadow_glsl(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                              const TemplateLibrary& templates) {
  return render(templates.file("shadow_pass.glsl"),
                {{"version", STYLC_VERSION},
                 {"source", comment_text(source_name)},
                 {"style", comment_text(m.name)},
                 {"light", comment_text(m.lights[pass.light].name)},
                 {"matrix", pass.resources.shadow_uniform[pass.light]},
                 {"size", std::to_string(pass.size)},
                 {"declarations", uniform_block_declaration(pass.resources, m)},
                 {"varyings", varying_declarations(pass.varyings)}});
}

}  // namespace stylc
