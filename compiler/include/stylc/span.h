#pragma once
// A location in a style file. Every syntax node, resolved entity and IR node carries one, so
// diagnostics found late (in lowering, in the backend) still point at the user's text.
#include <cstdint>

namespace stylc {

struct Span {
  uint32_t line = 0;    // 1-based; 0 means "no location" (whole file)
  uint32_t column = 0;  // 1-based, in bytes
  uint32_t length = 1;  // bytes underlined by the caret line

  bool valid() const { return line != 0; }
  Span advanced(uint32_t columns, uint32_t len = 1) const {
    return Span{line, column + columns, len};
  }
};

}  // namespace stylc
