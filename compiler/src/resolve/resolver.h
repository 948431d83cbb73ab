#pragma once
// Stage 2, resolve: syntax tree to Style. Every user error in the style's text is found here.
#include <optional>
#include <string>
#include <vector>

#include "reader/syntax.h"
#include "stylc/style.h"

namespace stylc {

class Source;
class Diagnostics;

// `default_name` is used when the style has no `name:` (the file's stem). `images`, when given,
// receives every image file the style names and where, even when the style has errors.
std::optional<Style> resolve_style(const Source& source, const SNode& root, const std::string& default_name,
                                   Diagnostics& diags, std::vector<std::pair<std::string, Span>>* images = nullptr);

// apply_quality_setting() and quality_settings() are declared with Quality in stylc/style.h.

}  // namespace stylc
