#pragma once
// The shape shared by `lights:`, `maps:` and `noise:`: a mapping from names (usable in behavior
// expressions) to definitions, with a cap on the count and no name twice.
#include <functional>
#include <string>
#include <vector>

#include "expr/expr_parser.h"
#include "resolve/context.h"
#include "resolve/values.h"

namespace stylc {

// Calls `define(name_key, value)` for each well-formed, new name; `existing` are the entries
// defined so far (anything with `name` and `span`), checked for duplicates.
template <class T>
void for_each_named_entry(ResolveContext& ctx, const SNode& node, const char* section, const char* kind, size_t max,
                          const std::vector<T>& existing,
                          const std::function<void(const SNode& key, const SNode& value)>& define) {
  if (!node.is_map()) {
    ctx.diags.error(node.span, std::string("expected a mapping of ") + kind + " names to " + kind + "s for '" + section +
                                   "', got " + node.describe());
    return;
  }
  for (const auto& [key, value] : node.entries) {
    if (!key.is_scalar() || !is_expression_name(key.scalar)) {
      invalid_name(ctx, key, kind);
      continue;
    }
    if (existing.size() >= max) {
      ctx.diags.error(key.span, std::string("too many ") + kind + "s: at most " + std::to_string(max));
      return;
    }
    bool duplicate = false;
    for (const auto& e : existing) {
      if (e.name != key.scalar) continue;
      auto& d = ctx.diags.error(key.span, std::string("duplicate ") + kind + " '" + key.scalar + "'");
      Diagnostics::note(d, e.span, "first defined here");
      duplicate = true;
    }
    if (!duplicate) define(key, value);
  }
}

}  // namespace stylc
