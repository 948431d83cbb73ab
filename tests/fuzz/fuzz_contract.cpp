#include "fuzz_contract.h"

#include "stylc/compiler.h"

namespace stylc::fuzz {

namespace {

std::string check(const std::string& style_text, bool* compiled, bool front_end_only) {
  CompileOptions o;
  o.stop_after_glsl = front_end_only;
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
    if ((p.spirv.empty() && !front_end_only) || p.glsl.empty()) return "compile() succeeded without code for pass " + p.name;
  if (r.manifest.empty()) return "compile() succeeded without a manifest";
  return "";
}

}  // namespace

std::string check_contract(const std::string& style_text, bool* compiled) { return check(style_text, compiled, false); }

std::string check_front_end_contract(const std::string& style_text, bool* compiled) {
  return check(style_text, compiled, true);
}

}  // namespace stylc::fuzz
