#include "expr/expr_parser.h"

#include <gtest/gtest.h>

#include "stylc/diagnostics.h"

namespace stylc {
namespace {

std::string show(const ExprSyntax& e) {
  switch (e.kind) {
    case ExprSyntax::Kind::Number: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", e.number);
      return buf;
    }
    case ExprSyntax::Kind::Name: return e.name;
    case ExprSyntax::Kind::Call: {
      std::string s = e.name + "(";
      for (size_t i = 0; i < e.args.size(); ++i) s += (i ? "," : "") + show(e.args[i]);
      return s + ")";
    }
  }
  return "?";
}

std::string parse_ok(const std::string& text) {
  Diagnostics d;
  auto e = parse_expression(text, Span{1, 1, 1}, d);
  EXPECT_TRUE(e.has_value()) << text;
  EXPECT_FALSE(d.has_errors()) << text;
  return e ? show(*e) : "";
}

Diagnostic parse_error(const std::string& text) {
  Diagnostics d;
  auto e = parse_expression(text, Span{4, 10, 1}, d);
  EXPECT_FALSE(e.has_value()) << text;
  EXPECT_EQ(d.error_count(), 1u) << text;
  return d.all().empty() ? Diagnostic{} : d.all()[0];
}

}  // namespace

TEST(ExprParser, CallsNamesNumbersAndInfixMultiply) {
  EXPECT_EQ(parse_ok("diffuse(key)"), "diffuse(key)");
  EXPECT_EQ(parse_ok("silhouette"), "silhouette");
  EXPECT_EQ(parse_ok("0.25"), "0.25");
  EXPECT_EQ(parse_ok(".5"), "0.5");
  EXPECT_EQ(parse_ok("1e-1"), "0.1");
  EXPECT_EQ(parse_ok("a * b * c"), "multiply(a,b,c)");
  EXPECT_EQ(parse_ok("screen(map(silhouette, edge), curvature) * map(diffuse(key), shadow)"),
            "multiply(screen(map(silhouette,edge),curvature),map(diffuse(key),shadow))");
  EXPECT_EQ(parse_ok("(a * b) * c"), "multiply(multiply(a,b),c)");
  EXPECT_EQ(parse_ok("  diffuse ( )  "), "diffuse()");
  EXPECT_EQ(parse_ok("offset(diffuse, my-noise, -0.5)"), "offset(diffuse,my-noise,-0.5)");
}

TEST(ExprParser, BareNameAndEmptyCallDiffer) {
  Diagnostics d;
  auto bare = parse_expression("diffuse", Span{1, 1, 1}, d);
  auto call = parse_expression("diffuse()", Span{1, 1, 1}, d);
  ASSERT_TRUE(bare && call);
  EXPECT_FALSE(bare->has_parens);
  EXPECT_TRUE(call->has_parens);
}

TEST(ExprParser, ErrorsAreLocatedInTheStyleFile) {
  Diagnostic d = parse_error("diffuse(key");
  EXPECT_EQ(d.message, "unclosed '(' in call to 'diffuse'");
  EXPECT_EQ(d.span.line, 4u);
  EXPECT_EQ(d.span.column, 17u);  // origin column 10 + offset 7

  d = parse_error("a + b");
  EXPECT_EQ(d.message, "unexpected character '+' after the expression");
  EXPECT_EQ(d.span.column, 12u);

  EXPECT_EQ(parse_error("").message, "empty behavior expression");
  EXPECT_EQ(parse_error("map(a,)").message, "expected a number, a name or '(', found ')'");
  EXPECT_EQ(parse_error("a * ").message, "expected a number, a name or '(', found end of expression");
  EXPECT_EQ(parse_error("1e999").message, "number '1e999' is out of range");
  EXPECT_EQ(parse_error("1.2.3").message, "malformed number '1.2.3'");
  EXPECT_EQ(parse_error("(a").message, "unclosed '('");
  EXPECT_EQ(parse_error("f(a b)").message, "expected ',' or ')' in call to 'f', found 'b'");
  EXPECT_EQ(parse_error("dif\xc3\xa9").message, "unexpected character '\xc3\xa9' after the expression");
}

TEST(ExprParser, NestingAndLengthAreBounded) {
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += "invert(";
  deep += "a";
  for (int i = 0; i < 100; ++i) deep += ")";
  Diagnostic d = parse_error(deep);
  EXPECT_NE(d.message.find("nested too deeply"), std::string::npos);

  std::string parens(100000, '(');
  EXPECT_NE(parse_error(parens).message.find("too long"), std::string::npos);

  std::string ok;
  for (int i = 0; i < 60; ++i) ok += "invert(";
  ok += "a";
  for (int i = 0; i < 60; ++i) ok += ")";
  Diagnostics diags;
  EXPECT_TRUE(parse_expression(ok, Span{1, 1, 1}, diags).has_value());
}

TEST(ExprParser, ExpressionNames) {
  EXPECT_TRUE(is_expression_name("key"));
  EXPECT_TRUE(is_expression_name("rim-light_2"));
  EXPECT_FALSE(is_expression_name("2key"));
  EXPECT_FALSE(is_expression_name("a b"));
  EXPECT_FALSE(is_expression_name(""));
}

}  // namespace stylc
