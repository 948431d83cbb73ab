#pragma once
// What compile() promises for any input whatsoever (the fuzz target and the replay test share it):
// it returns, and either succeeds with validated SPIR-V for every pass, or fails with at least one
// error diagnostic that points into the style, none of them an internal compiler error.
#include <string>

namespace stylc::fuzz {

// The style is compiled as if it were tests/golden/good/fuzz.yaml (relative images resolve beside
// the seed styles that use them). Returns "" when the contract holds, else what broke it;
// `compiled`, when given, tells whether the style compiled.
std::string check_contract(const std::string& style_text, bool* compiled = nullptr);

// The same contract for the front half only (CompileOptions::stop_after_glsl): success means
// GLSL for every pass and a manifest, without glslang. The front-end fuzzer's contract.
std::string check_front_end_contract(const std::string& style_text, bool* compiled = nullptr);

}  // namespace stylc::fuzz
