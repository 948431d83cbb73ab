#pragma once
// UTF-8 checks for text and names that end up in JSON (the manifest) or in messages.
#include <cstddef>
#include <string>
#include <string_view>

namespace stylc {

// The offset of the first byte that is not part of well-formed UTF-8 (no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos.
size_t first_invalid_utf8(std::string_view text);

// `name` as a message can show it: control characters and bytes that are not UTF-8 as \xNN, so a
// file name with a newline or byte 0xFF neither breaks the message's line nor its encoding.
std::string printable_name(std::string_view name);

}  // namespace stylc
