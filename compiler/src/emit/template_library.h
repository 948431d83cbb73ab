#pragma once
// The GLSL snippet library (templates/, embedded at build time): whole-file templates with
// {{placeholders}}, library functions with `// requires:` dependencies, and the one-line node
// templates of templates/nodes.glsl.
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stylc {

const std::vector<std::pair<std::string_view, std::string_view>>& embedded_templates();

// A template that names an unknown placeholder, or a missing file, is a stylc bug.
struct TemplateError : std::logic_error {
  using std::logic_error::logic_error;
};

// Replaces every {{name}} in `text`; throws TemplateError for a name not in `values`.
std::string render(std::string_view text, const std::map<std::string, std::string>& values);

class TemplateLibrary {
 public:
  TemplateLibrary();  // from embedded_templates()
  explicit TemplateLibrary(const std::vector<std::pair<std::string_view, std::string_view>>& files);

  std::string_view file(const std::string& path) const;
  // `@name:` line of nodes.glsl.
  const std::string& node(const std::string& name) const;
  // Library functions (lib/NAME.glsl) for `wanted` and everything they require, in dependency
  // order, without their `// requires:` lines. `choices` picks an implementation for an abstract
  // name (e.g. "acos" -> "acos_builtin"), which is how accuracy knobs select snippets; `values`
  // fills the {{placeholders}} of the functions that have some (e.g. a stencil's width).
  std::string functions(const std::set<std::string>& wanted,
                        const std::map<std::string, std::string>& choices = {},
                        const std::map<std::string, std::string>& values = {}) const;

 private:
  std::map<std::string, std::string_view> files_;
  std::map<std::string, std::string> nodes_;
};

}  // namespace stylc
