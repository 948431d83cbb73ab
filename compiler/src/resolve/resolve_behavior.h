#pragma once
// Names and arity of behavior expressions: base parametrizations, operators, map/light/noise refs.
#include <optional>

#include "expr/expr_ast.h"
#include "resolve/context.h"

namespace stylc {

std::optional<Behavior> resolve_behavior(ResolveContext& ctx, const ExprSyntax& expr);

}  // namespace stylc
