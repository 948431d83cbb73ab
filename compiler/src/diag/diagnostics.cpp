#include "stylc/diagnostics.h"

#include <algorithm>

#include "stylc/source.h"

namespace stylc {
namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// A note at its error's own location repeats no source line: the caret is already above it.
void format_one(const Source& src, const Diagnostic& d, std::string& out, const Span* parent = nullptr) {
  out += src.path();
  if (d.span.valid()) {
    out += ':' + std::to_string(d.span.line) + ':' + std::to_string(d.span.column);
  }
  out += std::string(": ") + severity_name(d.severity) + ": " + d.message + '\n';
  if (!d.span.valid()) return;
  if (parent && parent->line == d.span.line && parent->column == d.span.column) return;
  std::string_view line = src.line(d.span.line);
  if (line.empty()) return;
  std::string gutter = std::to_string(d.span.line);
  uint32_t col = std::min<uint32_t>(d.span.column, static_cast<uint32_t>(line.size()) + 1);
  // A long line is shown as a window around the caret, marked with "...".
  constexpr size_t kWidth = 100, kBefore = 40;
  std::string prefix;
  if (line.size() > kWidth) {
    size_t start = col - 1 > kBefore ? col - 1 - kBefore : 0;
    start = std::min(start, line.size() - kWidth);
    std::string_view window = line.substr(start, kWidth);
    prefix = start > 0 ? "..." : "";
    out += ' ' + gutter + " | " + prefix + std::string(window) + (start + kWidth < line.size() ? "..." : "") + '\n';
    line = std::string_view(line).substr(start, kWidth);
    col -= static_cast<uint32_t>(start);
  } else {
    out += ' ' + gutter + " | " + std::string(line) + '\n';
  }
  out += ' ' + std::string(gutter.size(), ' ') + " | " + std::string(prefix.size(), ' ');
  // Tabs keep their width so the caret lines up under the text as the terminal shows it.
  for (uint32_t i = 1; i < col; ++i) out += line[i - 1] == '\t' ? '\t' : ' ';
  out += '^';
  uint32_t len = std::max<uint32_t>(d.span.length, 1);
  uint32_t room = static_cast<uint32_t>(line.size()) >= col ? static_cast<uint32_t>(line.size()) - col : 0;
  out += std::string(std::min(len - 1, room), '~');
  out += '\n';
}

}  // namespace

Diagnostic& Diagnostics::error(Span span, std::string message) {
  list_.push_back(Diagnostic{Severity::Error, span, std::move(message), {}});
  return list_.back();
}

Diagnostic& Diagnostics::warning(Span span, std::string message) {
  list_.push_back(Diagnostic{Severity::Warning, span, std::move(message), {}});
  return list_.back();
}

void Diagnostics::note(Diagnostic& d, Span span, std::string message) {
  d.notes.push_back(Diagnostic{Severity::Note, span, std::move(message), {}});
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

size_t Diagnostics::error_count() const {
  return std::count_if(list_.begin(), list_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

std::string Diagnostics::format(const Source& source) const {
  std::vector<const Diagnostic*> sorted;
  for (const auto& d : list_) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    if (a->span.line != b->span.line) return a->span.line < b->span.line;
    return a->span.column < b->span.column;
  });
  std::string out;
  for (const Diagnostic* d : sorted) {
    format_one(source, *d, out);
    for (const auto& n : d->notes) format_one(source, n, out, &d->span);
  }
  return out;
}

std::string Diagnostics::format_plain(const std::string& program) const {
  std::string out;
  for (const auto& d : list_) {
    out += program + ": " + severity_name(d.severity) + ": " + d.message + '\n';
    for (const auto& n : d.notes) out += program + ": note: " + n.message + '\n';
  }
  return out;
}

}  // namespace stylc
