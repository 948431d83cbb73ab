#pragma once
// Stage 2, resolve: syntax tree to Style. Every user error in the style's text is found here.
#include <optional>
#include <string>

#include "reader/syntax.h"
#include "resolve/style.h"

namespace stylc {

class Source;
class Diagnostics;

// `default_name` is used when the style has no `name:` (the file's stem).
std::optional<Style> resolve_style(const Source& source, const SNode& root, const std::string& default_name,
                                   Diagnostics& diags);

// One `--quality KEY=VALUE` setting applied over `quality`, checked by the quality section's own
// rules. False, with a one-line message in `error`, for an unknown key or a bad value.
bool apply_quality_setting(const std::string& setting, Quality& quality, std::string& error);

}  // namespace stylc
