#pragma once
// Parses a behavior expression written inside a YAML scalar. `origin` is the span of the scalar's
// first character, so every token gets its own column in the style file.
#include <optional>
#include <string_view>

#include "expr/expr_ast.h"

namespace stylc {

class Diagnostics;

struct ExprLimits {
  int max_depth = 64;
  size_t max_length = 4096;
};

std::optional<ExprSyntax> parse_expression(std::string_view text, Span origin, Diagnostics& diags,
                                           const ExprLimits& limits = {});

// Names usable inside expressions (lights, maps, noises).
bool is_expression_name(std::string_view name);

}  // namespace stylc
