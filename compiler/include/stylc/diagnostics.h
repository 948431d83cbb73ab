#pragma once
// Diagnostics in the form compilers use: `file:line:col: error: message`, the source line with a
// caret, then `note:` lines. Every stage reports into one list so a run shows all errors at once.
#include <string>
#include <vector>

#include "stylc/span.h"

namespace stylc {

class Source;

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  Span span;
  std::string message;
  std::vector<Diagnostic> notes;  // severity Note; printed right after their parent
};

class Diagnostics {
 public:
  // Returns the diagnostic so callers can attach notes.
  Diagnostic& error(Span span, std::string message);
  Diagnostic& warning(Span span, std::string message);
  static void note(Diagnostic& d, Span span, std::string message);

  bool has_errors() const;
  size_t error_count() const;
  const std::vector<Diagnostic>& all() const { return list_; }

  // Ordered by position (stable), so output reads top to bottom however stages found them.
  std::string format(const Source& source) const;
  // For diagnostics that have no style file (command-line errors): `stylc: error: ...`.
  std::string format_plain(const std::string& program) const;

 private:
  std::vector<Diagnostic> list_;
};

}  // namespace stylc
