#pragma once
// Table-driven processing of a YAML mapping, one small function per key (as matc does), but with
// unknown keys as located errors with a did-you-mean, duplicate keys reported, and required keys
// checked against the mapping's span.
#include <span>
#include <string>
#include <vector>

#include "diag/suggest.h"
#include "resolve/context.h"

namespace stylc {

template <class T>
struct KeyRule {
  const char* key;
  bool required;
  void (*handle)(ResolveContext& ctx, const SNode& value, T& target);
};

// `what` names the mapping in messages, e.g. "layer 'rim'" or "light 'key'".
template <class T>
bool process_keys(ResolveContext& ctx, const SNode& map, const std::string& what, std::span<const KeyRule<T>> rules,
                  T& target) {
  if (!map.is_map()) {
    ctx.diags.error(map.span, "expected a mapping for " + what + ", got " + map.describe());
    return false;
  }
  std::vector<const SNode*> seen(rules.size(), nullptr);
  for (const auto& [key, value] : map.entries) {
    if (!key.is_scalar()) {
      ctx.diags.error(key.span, "keys of " + what + " are names, got " + key.describe());
      continue;
    }
    size_t index = rules.size();
    for (size_t i = 0; i < rules.size(); ++i)
      if (key.scalar == rules[i].key) index = i;
    if (index == rules.size()) {
      std::vector<std::string> names;
      for (const auto& r : rules) names.emplace_back(r.key);
      auto& d = ctx.diags.error(key.span, "unknown key '" + key.scalar + "' in " + what);
      if (auto m = closest_match(key.scalar, names)) Diagnostics::note(d, key.span, "did you mean '" + *m + "'?");
      continue;
    }
    if (seen[index]) {
      auto& d = ctx.diags.error(key.span, "duplicate key '" + key.scalar + "' in " + what);
      Diagnostics::note(d, seen[index]->span, "first given here");
      continue;
    }
    seen[index] = &key;
    rules[index].handle(ctx, value, target);
  }
  bool complete = true;
  for (size_t i = 0; i < rules.size(); ++i) {
    if (rules[i].required && !seen[i]) {
      ctx.diags.error(map.span, what + " is missing the required key '" + rules[i].key + "'");
      complete = false;
    }
  }
  return complete;
}

// The value of `key` in a mapping, or nullptr.
inline const SNode* find_key(const SNode& map, const char* key) {
  for (const auto& [k, v] : map.entries)
    if (k.is_scalar() && k.scalar == key) return &v;
  return nullptr;
}

}  // namespace stylc
