#pragma once
// The text of one style file, kept for the whole compilation so diagnostics can quote lines.
#include <string>
#include <string_view>
#include <vector>

namespace stylc {

class Source {
 public:
  Source(std::string path, std::string text);
  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  // Line `line` (1-based) without its newline; empty when out of range.
  std::string_view line(uint32_t line) const;
  // Byte offset of line/column (1-based), or npos when out of range.
  size_t offset(uint32_t line, uint32_t column) const;
  uint32_t line_count() const { return static_cast<uint32_t>(line_starts_.size()); }

 private:
  std::string path_;
  std::string text_;
  std::vector<size_t> line_starts_;
};

}  // namespace stylc
