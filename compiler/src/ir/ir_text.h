#pragma once
// Spelling shared by the IR printer (ir.cpp) and parser (ir_parse.cpp): how names and strings
// are written, and the keywords of enumerations.
#include <cctype>
#include <string>
#include <string_view>

namespace stylc::ir::text {

inline constexpr const char* kInterpolations[] = {"linear", "smooth", "constant"};  // Interpolation order
inline constexpr const char* kBlends[] = {"normal", "multiply", "screen", "overlay", "add"};  // BlendMode order

// A name that needs no quotes: letters, digits, '_', '-' and '.', not starting with a digit,
// '-' or '.'.
inline bool plain(std::string_view s) {
  if (s.empty()) return false;
  const unsigned char first = static_cast<unsigned char>(s[0]);
  if (!(std::isalpha(first) || first == '_')) return false;
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '-' || c == '.')) return false;
  }
  return true;
}

// 'text' with \\, \' and control characters escaped (\n, \r, \t, \xHH).
inline std::string quoted(std::string_view s) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\\' || c == '\'') out += std::string("\\") + c;
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    else out += c;
  }
  return out + "'";
}

inline std::string name(std::string_view s) { return plain(s) ? std::string(s) : quoted(s); }
// A layer's colour map: `grey` is the keyword for none, so a map of that name is quoted.
inline std::string map_name(const std::string& printed) { return printed == "grey" ? quoted(printed) : printed; }

}  // namespace stylc::ir::text
