#include "test_util.h"

#include <gtest/gtest.h>

#include "lower/lower.h"
#include "reader/yaml_reader.h"
#include "resolve/resolver.h"
#include "stylc/spirv.h"

namespace stylc::test {

CompileResult compile_text(const std::string& yaml, const std::string& path) {
  CompileOptions o;
  o.style_path = path;
  o.style_text = yaml;
  o.output_path = "/nonexistent/out.glsl";
  return compile(o);
}

Lowered lower_text(const std::string& yaml) {
  Diagnostics diags;
  Source src("test.yaml", yaml);
  auto root = read_yaml(src, diags);
  EXPECT_TRUE(root.has_value()) << diags.format(src);
  Lowered out;
  if (!root) return out;
  auto style = resolve_style(src, *root, "test", diags);
  EXPECT_TRUE(style.has_value()) << diags.format(src);
  if (!style) return out;
  out.style = std::move(*style);
  out.module = lower(out.style);
  EXPECT_EQ(ir::verify(out.module), "") << "invalid IR after lowering";
  return out;
}

std::string ir_text(const ir::Module& m) {
  // The nodes and layers: the declarations (style, quality, light, param, map, noise lines)
  // come first and are left out.
  const std::string all = ir::print(m, false);
  size_t at = 0;
  while (at < all.size() && all[at] != '%' && all.compare(at, 6, "layer ") != 0) {
    const size_t nl = all.find('\n', at);
    at = nl == std::string::npos ? all.size() : nl + 1;
  }
  return all.substr(at);
}

ir::Module parse_ir(const std::string& text) {
  std::string error;
  auto m = ir::parse(text, error);
  EXPECT_TRUE(m.has_value()) << error << "\n" << text;
  if (!m) return {};
  EXPECT_EQ(ir::verify(*m), "") << text;
  return std::move(*m);
}

std::string style_with(const std::string& behavior, const std::string& extra) {
  return "stylc: 1\n"
         "lights:\n  key: { azimuth: 0, elevation: 90 }\n"
         "maps:\n"
         "  toon: { stops: [[0, 0], [0.5, 0], [0.5, 1], [1, 1]] }\n"
         "  ident: { stops: [[0, 0], [1, 1]] }\n"
         "  warm: { stops: [[0, \"#000000\"], [1, \"#ffffff\"]] }\n"
         "layers:\n"
         "  - behavior: \"" + behavior + "\"\n" + extra;
}

void expect_spirv_keeps_precise(const std::string& glsl) {
  std::string log;
  auto words = compile_glsl_fragment(glsl, log);
  ASSERT_TRUE(words) << log;
  EXPECT_EQ(validate_spirv(*words), "");
  auto opt = optimize_spirv(*words, log);
  ASSERT_TRUE(opt) << log;
  EXPECT_EQ(validate_spirv(*opt), "");
  EXPECT_NE(disassemble_spirv(*opt).find("NoContraction"), std::string::npos);
}

}  // namespace stylc::test
