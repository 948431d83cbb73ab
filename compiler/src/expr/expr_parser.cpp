#include "expr/expr_parser.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "stylc/diagnostics.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

struct Token {
  enum class Kind { Number, Name, LParen, RParen, Comma, Star, End, Bad };
  Kind kind;
  size_t pos;
  size_t length;
  double number = 0;
};

class Parser {
 public:
  Parser(std::string_view text, Span origin, Diagnostics& diags, const ExprLimits& limits)
      : text_(text), origin_(origin), diags_(diags), limits_(limits) {
    advance();
  }

  std::optional<ExprSyntax> parse() {
    if (tok_.kind == Token::Kind::End) {
      diags_.error(span(tok_), "empty behavior expression");
      return std::nullopt;
    }
    auto e = expr(0);
    if (!e) return std::nullopt;
    if (tok_.kind != Token::Kind::End) {
      error_at(tok_, "unexpected " + describe(tok_) + " after the expression");
      return std::nullopt;
    }
    return e;
  }

 private:
  Span span(const Token& t) const {
    return origin_.advanced(static_cast<uint32_t>(t.pos), static_cast<uint32_t>(std::max<size_t>(t.length, 1)));
  }

  void error_at(const Token& t, std::string msg) {
    if (!failed_) diags_.error(span(t), std::move(msg));
    failed_ = true;
  }

  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Token::Kind::End: return "end of expression";
      case Token::Kind::Bad: return "character '" + std::string(text_.substr(t.pos, t.length)) + "'";
      default: return "'" + std::string(text_.substr(t.pos, t.length)) + "'";
    }
  }

  void advance() {
    size_t i = pos_;
    while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
    tok_ = Token{Token::Kind::End, i, 0};
    if (i >= text_.size()) {
      pos_ = i;
      return;
    }
    char c = text_[i];
    auto single = [&](Token::Kind k) {
      tok_ = Token{k, i, 1};
      pos_ = i + 1;
    };
    if (c == '(') return single(Token::Kind::LParen);
    if (c == ')') return single(Token::Kind::RParen);
    if (c == ',') return single(Token::Kind::Comma);
    if (c == '*') return single(Token::Kind::Star);
    if (name_start(c)) {
      size_t j = i + 1;
      while (j < text_.size() && name_char(text_[j])) ++j;
      tok_ = Token{Token::Kind::Name, i, j - i};
      pos_ = j;
      return;
    }
    if (digit(c) || c == '.' || ((c == '-' || c == '+') && i + 1 < text_.size() &&
                                 (digit(text_[i + 1]) || text_[i + 1] == '.'))) {
      size_t j = i + 1;
      while (j < text_.size() && (digit(text_[j]) || text_[j] == '.')) ++j;
      if (j < text_.size() && (text_[j] == 'e' || text_[j] == 'E')) {
        size_t k = j + 1;
        if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
        if (k < text_.size() && digit(text_[k])) {
          j = k;
          while (j < text_.size() && digit(text_[j])) ++j;
        }
      }
      size_t begin = text_[i] == '+' ? i + 1 : i;
      double v = 0;
      auto [ptr, ec] = std::from_chars(text_.data() + begin, text_.data() + j, v);
      tok_ = Token{Token::Kind::Number, i, j - i, v};
      pos_ = j;
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(v))) {
        error_at(tok_, "number '" + std::string(text_.substr(i, j - i)) + "' is out of range");
      } else if (ec != std::errc() || ptr != text_.data() + j) {
        error_at(tok_, "malformed number '" + std::string(text_.substr(i, j - i)) + "'");
      }
      return;
    }
    // One UTF-8 sequence at a time, so the message quotes a whole character.
    size_t len = 1;
    while (i + len < text_.size() && (static_cast<unsigned char>(text_[i + len]) & 0xC0) == 0x80) ++len;
    tok_ = Token{Token::Kind::Bad, i, len};
    pos_ = i + len;
  }

  std::optional<ExprSyntax> expr(int depth) {
    auto lhs = primary(depth);
    if (!lhs) return std::nullopt;
    if (tok_.kind != Token::Kind::Star) return lhs;
    ExprSyntax call;
    call.kind = ExprSyntax::Kind::Call;
    call.name = "multiply";
    call.infix = true;
    call.has_parens = true;
    call.span = span(tok_);
    call.args.push_back(std::move(*lhs));
    while (tok_.kind == Token::Kind::Star) {
      advance();
      auto rhs = primary(depth);
      if (!rhs) return std::nullopt;
      call.args.push_back(std::move(*rhs));
    }
    if (mutant("parser-drops-last-factor") && call.args.size() > 2) call.args.pop_back();
    return call;
  }

  std::optional<ExprSyntax> primary(int depth) {
    if (failed_) return std::nullopt;
    if (depth >= limits_.max_depth) {
      error_at(tok_, "expression nested too deeply (more than " + std::to_string(limits_.max_depth) + " levels)");
      return std::nullopt;
    }
    Token t = tok_;
    switch (t.kind) {
      case Token::Kind::Number: {
        advance();
        ExprSyntax e;
        e.kind = ExprSyntax::Kind::Number;
        e.span = span(t);
        e.number = t.number;
        return failed_ ? std::nullopt : std::optional<ExprSyntax>(e);
      }
      case Token::Kind::Name: {
        advance();
        ExprSyntax e;
        e.kind = ExprSyntax::Kind::Name;
        e.span = span(t);
        e.name = std::string(text_.substr(t.pos, t.length));
        if (tok_.kind != Token::Kind::LParen) return e;
        e.kind = ExprSyntax::Kind::Call;
        e.has_parens = true;
        Token open = tok_;
        advance();
        if (tok_.kind == Token::Kind::RParen) {
          advance();
          return e;
        }
        while (true) {
          auto arg = expr(depth + 1);
          if (!arg) return std::nullopt;
          e.args.push_back(std::move(*arg));
          if (tok_.kind == Token::Kind::Comma) {
            advance();
            continue;
          }
          if (tok_.kind == Token::Kind::RParen) {
            advance();
            return e;
          }
          if (tok_.kind == Token::Kind::End) {
            error_at(open, "unclosed '(' in call to '" + e.name + "'");
          } else {
            error_at(tok_, "expected ',' or ')' in call to '" + e.name + "', found " + describe(tok_));
          }
          return std::nullopt;
        }
      }
      case Token::Kind::LParen: {
        advance();
        auto inner = expr(depth + 1);
        if (!inner) return std::nullopt;
        if (tok_.kind != Token::Kind::RParen) {
          if (tok_.kind == Token::Kind::End) error_at(t, "unclosed '('");
          else error_at(tok_, "expected ')', found " + describe(tok_));
          return std::nullopt;
        }
        advance();
        return inner;
      }
      default:
        error_at(t, "expected a number, a name or '(', found " + describe(t));
        return std::nullopt;
    }
  }

  std::string_view text_;
  Span origin_;
  Diagnostics& diags_;
  const ExprLimits& limits_;
  size_t pos_ = 0;
  Token tok_{Token::Kind::End, 0, 0};
  bool failed_ = false;
};

}  // namespace

std::optional<ExprSyntax> parse_expression(std::string_view text, Span origin, Diagnostics& diags,
                                           const ExprLimits& limits) {
  if (text.size() > limits.max_length) {
    diags.error(origin, "behavior expression too long: " + std::to_string(text.size()) + " characters (at most " +
                            std::to_string(limits.max_length) + ")");
    return std::nullopt;
  }
  return Parser(text, origin, diags, limits).parse();
}

bool is_expression_name(std::string_view name) {
  if (name.empty() || !name_start(name[0])) return false;
  for (char c : name)
    if (!name_char(c)) return false;
  return true;
}

}  // namespace stylc
