#pragma once
// A 5x7 bitmap font for the plots' axis and point labels. Hand-written (the classic 5x7 LCD
// glyph shapes, ASCII 32..126) because Debian 12 packages no small plotting or text-rendering
// library for C++ that fits here (no matplotlib-like C++ library; FreeType would need a font
// file and a layout of its own).
#include <cstdint>
#include <functional>
#include <string>

namespace bench {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// Column bits of `c` (bit 0 = top row); '?' for characters outside 32..126.
const uint8_t* glyph(char c);

// Calls set(x, y) for every lit pixel of `text` drawn with its top-left corner at (x, y), each
// font pixel a scale x scale block. Returns the width drawn.
int draw_text(const std::string& text, int x, int y, int scale, const std::function<void(int, int)>& set);
inline int text_width(const std::string& text, int scale) { return static_cast<int>(text.size()) * kGlyphAdvance * scale; }

}  // namespace bench
