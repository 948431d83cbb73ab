#include "diag/utf8.h"

#include <cstdio>

namespace stylc {

namespace {

// The length of the well-formed UTF-8 sequence at s[0], or 0 when it is not one.
size_t sequence_length(const unsigned char* s, size_t n) {
  const unsigned char c = s[0];
  size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c < 0x80) len = 1;
  else if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c >= 0xE0 && c <= 0xEF) len = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) len = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (len > n) return 0;
  for (size_t k = 1; k < len; ++k) {
    const unsigned char b = s[k];
    if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return 0;
  }
  return len;
}

}  // namespace

// yaml-cpp passes such bytes through into scalars, and the manifest's JSON writer then throws
// (found by the fuzzer: a name with byte 0xFD); so do file names, which on Linux are bytes.
size_t first_invalid_utf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  for (size_t i = 0; i < text.size();) {
    const size_t len = sequence_length(s + i, text.size() - i);
    if (len == 0) return i;
    i += len;
  }
  return std::string::npos;
}

std::string printable_name(std::string_view name) {
  const auto* s = reinterpret_cast<const unsigned char*>(name.data());
  std::string out;
  for (size_t i = 0; i < name.size();) {
    const size_t len = sequence_length(s + i, name.size() - i);
    if (len == 0 || s[i] < 0x20 || s[i] == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", s[i]);
      out += hex;
      ++i;
      continue;
    }
    out.append(name.substr(i, len));
    i += len;
  }
  return out;
}

}  // namespace stylc
