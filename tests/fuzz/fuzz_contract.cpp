#include "fuzz_contract.h"

#include "stylc/compiler.h"

namespace stylc::fuzz {

std::string check_contract(const std::string& style_text, bool* compiled) {
  CompileOptions o;
  o.style_path = "tests/golden/good/fuzz.yaml";
  o.style_text = style_text;
  o.output_path = "out/fuzz.glsl";  // compile() writes nothing; this only names the passes
  const CompileResult r = compile(o);
  if (compiled) *compiled = r.ok;
  for (const Diagnostic& d : r.diagnostics.all())
    if (d.severity == Severity::Error && d.message.rfind("internal compiler error", 0) == 0)
      return r.diagnostics_text;
  if (!r.ok) {
    if (!r.diagnostics.has_errors()) return "compile() failed without an error diagnostic";
    if (r.diagnostics_text.empty()) return "compile() failed with empty diagnostic text";
    return "";
  }
  if (r.passes.empty()) return "compile() succeeded without a pass";
  for (const PassArtifact& p : r.passes)
    if (p.spirv.empty() || p.glsl.empty()) return "compile() succeeded without code for pass " + p.name;
  return "";
}

}  // namespace stylc::fuzz
