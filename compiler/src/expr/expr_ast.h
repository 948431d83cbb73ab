#pragma once
// The syntax of a behavior expression, before names are resolved:
//   expr    := primary ('*' primary)*
//   primary := NUMBER | NAME [ '(' [ expr (',' expr)* ] ')' ] | '(' expr ')'
// `a * b` is parsed as the call multiply(a, b) so the resolver sees one form.
#include <string>
#include <vector>

#include "stylc/span.h"

namespace stylc {

struct ExprSyntax {
  enum class Kind { Number, Name, Call };
  Kind kind = Kind::Number;
  Span span;                       // the number, the name, or the call's name
  double number = 0;
  std::string name;
  bool has_parens = false;         // `diffuse()` versus bare `diffuse`
  bool infix = false;              // came from `*`
  std::vector<ExprSyntax> args;
};

}  // namespace stylc
