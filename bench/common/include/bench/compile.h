#pragma once
// Compiling a style for a benchmark: in process, SPIR-V target, with quality overrides applied
// like the style's own quality: section (stylc::CompileOptions::quality.settings).
#include <optional>
#include <string>
#include <vector>

#include "stylc/compiler.h"

namespace bench {

// Throws std::runtime_error with the compiler's diagnostics when the style does not compile.
stylc::CompileResult compile_style(const std::string& path, const std::vector<std::string>& settings = {});

// Nullopt when this build's compiler accepts the "key=value" setting; otherwise its message
// (a knob not implemented yet is then reported as "not available in this build").
std::optional<std::string> rejected_setting(const std::string& setting);

// Whether two compiles produce the same code and maps: every pass's SPIR-V and the atlas
// (format, size and texels). Then a knob has no effect on that style and is not measured.
bool same_artifacts(const stylc::CompileResult& a, const stylc::CompileResult& b);

// SPIR-V instructions summed over every pass (unoptimized, what the runtime runs).
size_t spirv_instructions(const stylc::CompileResult& compiled);

// The example styles of styles/ (sorted paths); `filter` keeps those whose stem contains one of
// its comma-separated words (empty: all).
std::vector<std::string> example_styles(const std::string& filter = "");
std::string style_name(const std::string& path);  // the file's stem
std::string source_dir();                          // the repository root

}  // namespace bench
