#include "stylc/source.h"

namespace stylc {

Source::Source(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

std::string_view Source::line(uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  size_t begin = line_starts_[line - 1];
  size_t end = text_.find('\n', begin);
  if (end == std::string::npos) end = text_.size();
  if (end > begin && text_[end - 1] == '\r') --end;
  return std::string_view(text_).substr(begin, end - begin);
}

size_t Source::offset(uint32_t line, uint32_t column) const {
  if (line == 0 || line > line_starts_.size() || column == 0) return std::string::npos;
  size_t off = line_starts_[line - 1] + column - 1;
  return off <= text_.size() ? off : std::string::npos;
}

}  // namespace stylc
