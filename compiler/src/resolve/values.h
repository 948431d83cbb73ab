#pragma once
// Typed reads of YAML values. Each returns nullopt after reporting an error that names the
// expected type or range, so a caller keeps going and all errors of a file surface in one run.
#include <optional>
#include <string>
#include <vector>

#include "resolve/context.h"

namespace stylc {

struct Range {
  double lo, hi;
  bool lo_open = false;  // (lo, hi]
};

std::optional<double> read_number(ResolveContext& ctx, const SNode& node, const std::string& what);
std::optional<double> read_number(ResolveContext& ctx, const SNode& node, const std::string& what, Range range);
std::optional<long long> read_integer(ResolveContext& ctx, const SNode& node, const std::string& what,
                                      long long lo, long long hi);
std::optional<bool> read_bool(ResolveContext& ctx, const SNode& node, const std::string& what);
std::optional<std::string> read_string(ResolveContext& ctx, const SNode& node, const std::string& what);
// A name the generated code and the manifest repeat (the style's, a layer's): a string without
// control characters (a newline or NUL in a name is a located error, never text in a shader).
std::optional<std::string> read_name(ResolveContext& ctx, const SNode& node, const std::string& what);
// One of `choices`, with did-you-mean; returns the index.
std::optional<size_t> read_enum(ResolveContext& ctx, const SNode& node, const std::string& what,
                                const std::vector<std::string>& choices);
// "#rrggbb", "#rrggbbaa", [r, g, b] or [r, g, b, a] with floats in [0, 1].
std::optional<Color> read_color(ResolveContext& ctx, const SNode& node, const std::string& what);
bool looks_like_color(const SNode& node);
// The scalar as a YAML core-schema number, without reporting anything.
std::optional<double> scalar_number(const SNode& node);

std::string format_number(double v);

// Reports a light/map/noise name that expressions could not refer to.
void invalid_name(ResolveContext& ctx, const SNode& key, const char* kind);

}  // namespace stylc
