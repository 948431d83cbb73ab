#include "resolve/values.h"

#include <charconv>
#include <cstdio>
#include <cmath>

#include "diag/suggest.h"

namespace stylc {
namespace {

Diagnostic& expected(ResolveContext& ctx, const SNode& node, const std::string& what, const std::string& type) {
  return ctx.diags.error(node.span, "expected " + type + " for " + what + ", got " + node.describe());
}

std::string range_text(Range r) {
  return std::string(r.lo_open ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) + "]";
}

bool is_special_float(const std::string& s) {
  static const char* names[] = {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF",
                                "-.inf", "-.Inf", "-.INF", "nan", "NaN", "inf", "Inf", "-inf", "infinity"};
  for (const char* n : names)
    if (s == n) return true;
  return false;
}

}  // namespace

std::string format_number(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, p) : std::string("?");
}

std::optional<double> scalar_number(const SNode& node) {
  if (!node.is_scalar() || node.quoted || node.scalar.empty()) return std::nullopt;
  const std::string& s = node.scalar;
  size_t begin = s[0] == '+' ? 1 : 0;
  double v = 0;
  auto [ptr, ec] = std::from_chars(s.data() + begin, s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> read_number(ResolveContext& ctx, const SNode& node, const std::string& what) {
  if (node.is_scalar() && !node.quoted && is_special_float(node.scalar)) {
    ctx.diags.error(node.span, what + " must be a finite number, got '" + node.scalar + "'");
    return std::nullopt;
  }
  if (node.is_scalar() && !node.quoted) {
    const std::string& s = node.scalar;
    size_t begin = !s.empty() && s[0] == '+' ? 1 : 0;
    double v = 0;
    auto [ptr, ec] = std::from_chars(s.data() + begin, s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range) {
      ctx.diags.error(node.span, what + " is out of range: '" + s + "'");
      return std::nullopt;
    }
    if (ec == std::errc() && ptr == s.data() + s.size()) {
      if (!std::isfinite(v)) {
        ctx.diags.error(node.span, what + " must be a finite number, got '" + s + "'");
        return std::nullopt;
      }
      return v;
    }
  }
  expected(ctx, node, what, "a number");
  return std::nullopt;
}

std::optional<double> read_number(ResolveContext& ctx, const SNode& node, const std::string& what, Range r) {
  auto v = read_number(ctx, node, what);
  if (!v) return std::nullopt;
  bool below = r.lo_open ? *v <= r.lo : *v < r.lo;
  if (below || *v > r.hi) {
    ctx.diags.error(node.span, what + " must be in " + range_text(r) + ", got " + format_number(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<long long> read_integer(ResolveContext& ctx, const SNode& node, const std::string& what,
                                      long long lo, long long hi) {
  auto v = read_number(ctx, node, what);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v)) {
    ctx.diags.error(node.span, "expected an integer for " + what + ", got " + format_number(*v));
    return std::nullopt;
  }
  if (*v < static_cast<double>(lo) || *v > static_cast<double>(hi)) {
    ctx.diags.error(node.span, what + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                   "], got " + format_number(*v));
    return std::nullopt;
  }
  return static_cast<long long>(*v);
}

std::optional<bool> read_bool(ResolveContext& ctx, const SNode& node, const std::string& what) {
  if (node.is_scalar() && !node.quoted) {
    const std::string& s = node.scalar;
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  expected(ctx, node, what, "true or false");
  return std::nullopt;
}

std::optional<std::string> read_string(ResolveContext& ctx, const SNode& node, const std::string& what) {
  if (node.is_scalar()) return node.scalar;
  expected(ctx, node, what, "a string");
  return std::nullopt;
}

std::optional<std::string> read_name(ResolveContext& ctx, const SNode& node, const std::string& what) {
  auto s = read_string(ctx, node, what);
  if (!s) return std::nullopt;
  for (size_t i = 0; i < s->size(); ++i) {
    const unsigned char c = static_cast<unsigned char>((*s)[i]);
    if (c >= 0x20 && c != 0x7f) continue;
    char code[8];
    std::snprintf(code, sizeof code, "U+%04X", c);
    auto& d = ctx.diags.error(node.span, what + " contains a control character (" + code + ")");
    Diagnostics::note(d, node.span, "names are repeated in generated code and the manifest; use printable characters");
    return std::nullopt;
  }
  return s;
}

std::optional<size_t> read_enum(ResolveContext& ctx, const SNode& node, const std::string& what,
                                const std::vector<std::string>& choices) {
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) list += (i ? i + 1 == choices.size() ? " or " : ", " : "") + choices[i];
  if (!node.is_scalar()) {
    expected(ctx, node, what, list);
    return std::nullopt;
  }
  for (size_t i = 0; i < choices.size(); ++i)
    if (node.scalar == choices[i]) return i;
  auto& d = ctx.diags.error(node.span, "unknown " + what + " '" + node.scalar + "'; expected " + list);
  if (auto m = closest_match(node.scalar, choices)) Diagnostics::note(d, node.span, "did you mean '" + *m + "'?");
  return std::nullopt;
}

void invalid_name(ResolveContext& ctx, const SNode& key, const char* kind) {
  auto& d = ctx.diags.error(key.span, std::string("invalid ") + kind + " name " +
                                          (key.is_scalar() ? "'" + key.scalar + "'" : key.describe()));
  Diagnostics::note(d, key.span, "a name is a letter or '_' followed by letters, digits, '_' or '-'");
}

bool looks_like_color(const SNode& node) {
  if (node.is_scalar()) return !node.scalar.empty() && node.scalar[0] == '#';
  return node.is_sequence();
}

std::optional<Color> read_color(ResolveContext& ctx, const SNode& node, const std::string& what) {
  if (node.is_scalar() && !node.scalar.empty() && node.scalar[0] == '#') {
    const std::string& s = node.scalar;
    auto hex = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    bool ok = s.size() == 7 || s.size() == 9;
    for (size_t i = 1; ok && i < s.size(); ++i) ok = hex(s[i]) >= 0;
    if (!ok) {
      ctx.diags.error(node.span, "malformed color '" + s + "' for " + what + "; expected \"#rrggbb\" or \"#rrggbbaa\"");
      return std::nullopt;
    }
    Color c{0, 0, 0, 1};
    for (size_t i = 0; i * 2 + 1 < s.size(); ++i) c[i] = (hex(s[1 + 2 * i]) * 16 + hex(s[2 + 2 * i])) / 255.0;
    return c;
  }
  if (node.is_sequence()) {
    if (node.items.size() != 3 && node.items.size() != 4) {
      ctx.diags.error(node.span, "a color for " + what + " has 3 or 4 components, got " + std::to_string(node.items.size()));
      return std::nullopt;
    }
    Color c{0, 0, 0, 1};
    bool ok = true;
    static const char* channel[] = {"red", "green", "blue", "alpha"};
    for (size_t i = 0; i < node.items.size(); ++i) {
      auto v = read_number(ctx, node.items[i], std::string(channel[i]) + " of " + what, Range{0, 1});
      if (v) c[i] = *v;
      else ok = false;
    }
    if (!ok) return std::nullopt;
    return c;
  }
  expected(ctx, node, what, "a color (\"#rrggbb\", \"#rrggbbaa\", [r, g, b] or [r, g, b, a])");
  return std::nullopt;
}

}  // namespace stylc
