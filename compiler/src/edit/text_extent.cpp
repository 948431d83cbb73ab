#include "edit/text_extent.h"

namespace stylc::edit {
namespace {

bool blank_or_comment(std::string_view line) {
  const size_t k = line.find_first_not_of(" \t");
  return k == std::string_view::npos || line[k] == '#';
}

size_t indentation(std::string_view line) {
  const size_t k = line.find_first_not_of(' ');
  return k == std::string_view::npos ? line.size() : k;
}

// The offset just past a quoted scalar starting at `begin`, on its line; npos if it does not
// close there.
size_t quoted_end(const std::string& t, size_t begin) {
  const char q = t[begin];
  for (size_t j = begin + 1; j < t.size() && t[j] != '\n'; ++j) {
    if (q == '"' && t[j] == '\\') {
      ++j;
    } else if (t[j] == q) {
      if (q == '\'' && j + 1 < t.size() && t[j + 1] == '\'') {
        ++j;  // '' is a quote inside a single-quoted scalar
        continue;
      }
      return j + 1;
    }
  }
  return std::string::npos;
}

// The offset just past the bracket matching the one at `begin`, skipping quoted scalars and
// comments (a '#' after a space starts one); npos if the text ends first.
size_t flow_end(const std::string& t, size_t begin) {
  int depth = 0;
  for (size_t j = begin; j < t.size(); ++j) {
    const char c = t[j];
    if (c == '"' || c == '\'') {
      const size_t e = quoted_end(t, j);
      if (e == std::string::npos) return e;
      j = e - 1;
    } else if (c == '#' && (j == 0 || t[j - 1] == ' ' || t[j - 1] == '\t' || t[j - 1] == '\n')) {
      while (j < t.size() && t[j] != '\n') ++j;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      if (--depth == 0) return j + 1;
    }
  }
  return std::string::npos;
}

size_t line_begin(const Source& src, uint32_t line) {
  const size_t off = src.offset(line, 1);
  return off == std::string::npos ? src.text().size() : off;
}

}  // namespace

std::optional<Extent> value_extent(const Source& src, const SNode& node) {
  const std::string& t = src.text();
  const size_t begin = src.offset(node.span.line, node.span.column);
  if (begin == std::string::npos || begin >= t.size()) return std::nullopt;
  const char c = t[begin];
  if (node.is_scalar()) {
    if (!node.single_line || c == '|' || c == '>') return std::nullopt;
    if (c == '"' || c == '\'') {
      const size_t end = quoted_end(t, begin);
      if (end == std::string::npos) return std::nullopt;
      return Extent{begin, end};
    }
    // A plain scalar on one line is its text verbatim.
    if (t.compare(begin, node.scalar.size(), node.scalar) != 0) return std::nullopt;
    return Extent{begin, begin + node.scalar.size()};
  }
  if ((node.is_sequence() && c == '[') || (node.is_map() && c == '{')) {
    const size_t end = flow_end(t, begin);
    if (end == std::string::npos) return std::nullopt;
    return Extent{begin, end};
  }
  return std::nullopt;
}

std::optional<std::vector<Extent>> block_list_items(const Source& src, const SNode& list) {
  if (!list.is_sequence() || list.items.empty()) return std::nullopt;
  size_t dash = std::string::npos;
  std::vector<uint32_t> starts;
  for (const SNode& item : list.items) {
    const uint32_t line = item.span.line;
    const std::string_view text = src.line(line);
    const size_t k = indentation(text);
    // The item's own text follows its dash on the dash's line: `- name: base`.
    if (k >= text.size() || text[k] != '-' || k + 1 >= text.size() || text[k + 1] != ' ' || item.is_null() ||
        item.span.column <= k + 1 || (dash != std::string::npos && k != dash) ||
        (!starts.empty() && line <= starts.back()))
      return std::nullopt;
    dash = k;
    starts.push_back(line);
  }
  // Comments at the dash's column right above an item are about that item: they move with it.
  std::vector<uint32_t> first = starts;
  for (size_t i = 0; i < first.size(); ++i) {
    const uint32_t floor = i == 0 ? 0 : starts[i - 1];
    while (first[i] - 1 > floor) {
      const std::string_view above = src.line(first[i] - 1);
      const size_t k = indentation(above);
      if (k >= above.size() || above[k] != '#' || k != dash) break;
      --first[i];
    }
  }
  // The last item ends at the first line at or left of the dash that holds something; blank
  // lines and comments at the dash's column before that line belong to what follows.
  uint32_t end = starts.back() + 1;
  while (end <= src.line_count()) {
    const std::string_view l = src.line(end);
    if (!blank_or_comment(l) && indentation(l) <= dash) break;
    ++end;
  }
  while (end - 1 > starts.back()) {
    const std::string_view l = src.line(end - 1);
    if (!(blank_or_comment(l) && indentation(l) <= dash)) break;
    --end;
  }
  std::vector<Extent> items;
  for (size_t i = 0; i < first.size(); ++i)
    items.push_back(Extent{line_begin(src, first[i]), i + 1 < first.size() ? line_begin(src, first[i + 1]) : line_begin(src, end)});
  return items;
}

std::optional<Insertion> mapping_insertion(const Source& src, const SNode& map) {
  const std::string& t = src.text();
  if (!map.is_map()) return std::nullopt;
  const size_t begin = src.offset(map.span.line, map.span.column);
  if (begin == std::string::npos || begin >= t.size()) return std::nullopt;
  if (t[begin] == '{') return Insertion{begin + 1, true, ""};
  for (auto e = map.entries.rbegin(); e != map.entries.rend(); ++e) {
    const SNode& key = e->first;
    if (!key.is_scalar() || key.span.line == 0) continue;
    const auto value = value_extent(src, e->second);
    if (!value || e->second.span.line != key.span.line) continue;
    // The value must end on the key's line, with only a comment after it.
    const size_t eol = t.find('\n', value->begin);
    const size_t line_end = eol == std::string::npos ? t.size() : eol;
    if (value->end > line_end) continue;
    const std::string_view rest = std::string_view(t).substr(value->end, line_end - value->end);
    if (!blank_or_comment(rest) && rest.find_first_not_of(" \t\r") != std::string_view::npos) continue;
    const std::string_view line = src.line(key.span.line);
    // Only spaces, or the dash of the list item this mapping is, left of the key.
    const std::string_view left = line.substr(0, key.span.column - 1);
    if (left.find_first_not_of(" -") != std::string_view::npos) continue;
    return Insertion{eol == std::string::npos ? t.size() : eol + 1, false, std::string(key.span.column - 1, ' ')};
  }
  return std::nullopt;
}

std::string line_ending(const std::string& text) {
  const size_t eol = text.find('\n');
  return eol != std::string::npos && eol > 0 && text[eol - 1] == '\r' ? "\r\n" : "\n";
}

}  // namespace stylc::edit
