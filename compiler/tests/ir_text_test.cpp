// The IR text form: print and parse are inverse on every golden and example style, parse errors
// are located, and transforms are tested as IR text in, IR text out (Tint's IR tests).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_util.h"
#include "transforms/transform.h"

namespace stylc::test {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string roundtrip(const std::string& text) {
  std::string error;
  auto m = ir::parse(text, error);
  EXPECT_TRUE(m.has_value()) << error;
  return m ? ir::print(*m) : "";
}

std::string parse_error(const std::string& text) {
  std::string error;
  auto m = ir::parse(text, error);
  EXPECT_FALSE(m.has_value()) << text;
  return error;
}

TEST(IrText, EveryGoldenIrParsesBackToItself) {
  int files = 0;
  for (const char* dir : {"tests/golden/good", "tests/golden/styles"}) {
    for (const auto& e : fs::directory_iterator(fs::path(STYLC_SOURCE_DIR) / dir)) {
      if (e.path().extension() != ".ir") continue;
      const std::string text = read(e.path());
      EXPECT_EQ(roundtrip(text), text) << e.path();
      ++files;
    }
  }
  EXPECT_GT(files, 20);
}

TEST(IrText, EveryExampleStyleRoundTripsAndVerifies) {
  for (const auto& e : fs::directory_iterator(fs::path(STYLC_SOURCE_DIR) / "styles")) {
    if (e.path().extension() != ".yaml") continue;
    CompileOptions o;
    o.style_path = e.path().string();
    o.output_path = "/nonexistent/out.glsl";
    CompileResult r = compile(o);
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    for (bool spans : {true, false}) {
      const std::string text = ir::print(r.module, spans);
      ir::Module parsed = parse_ir(text);
      EXPECT_EQ(ir::print(parsed, spans), text) << e.path();
      EXPECT_EQ(parsed.nodes.size(), r.module.nodes.size());
      EXPECT_EQ(parsed.maps.size(), r.module.maps.size());
    }
  }
}

TEST(IrText, NamesThatAreNotPlainAreQuotedAndEscaped) {
  const std::string text =
      "style 'it''s'\n"
      "light 'key light' direction 0 0 1 intensity 1\n"
      "map grey color linear resolution 16 stops 0 (0, 0, 0, 1), 1 (1, 0.5, 0.25, 1)\n"
      "%0 = diffuse 'key light'\n"
      "layer 'a\\nb \\'c\\'': %0 color_map 'grey' blend normal opacity 1\n";
  std::string error;
  EXPECT_FALSE(ir::parse(text, error)) << "'it''s' is not the escape syntax";
  const std::string fixed = "style 'it\\'s'" + text.substr(text.find('\n'));
  ir::Module m = parse_ir(fixed);
  EXPECT_EQ(m.name, "it's");
  EXPECT_EQ(m.lights[0].name, "key light");
  EXPECT_EQ(m.layers[0].name, "a\nb 'c'");
  EXPECT_EQ(m.layers[0].color_map, 0);  // the quoted 'grey' is the map, not the keyword
  EXPECT_EQ(ir::print(m), fixed);
}

TEST(IrText, ErrorsNameTheLineAndColumn) {
  EXPECT_EQ(parse_error("style 'x'\n%0 = frobnicate\n"), "2:6: unknown operation 'frobnicate'");
  EXPECT_EQ(parse_error("%0 = invert %1\n"), "1:13: node %1 is not defined yet");
  EXPECT_EQ(parse_error("%1 = silhouette\n"), "1:1: expected %0 (nodes are numbered in order), got %1");
  EXPECT_EQ(parse_error("%0 = diffuse sun\n"), "1:14: unknown light 'sun'");
  EXPECT_EQ(parse_error("light a direction 0 0 1 intensity 1\nlight a direction 0 0 1 intensity 1\n"),
            "2:7: light 'a' declared twice");
  EXPECT_EQ(parse_error("quality acos=sometimes\n"),
            "1:9: --quality acos=sometimes: unknown acos mode 'sometimes'; expected exact, approx or builtin");
  EXPECT_EQ(parse_error("%0 = const 0.5 extra\n"), "1:16: unexpected 'extra'");
  EXPECT_EQ(parse_error("style 'open\n"), "1:7: unterminated string");
}

TEST(IrText, NumbersThatAreNotIntegersOrEscapesThatAreBadAreErrors) {
  EXPECT_EQ(parse_error("map m value linear resolution nan stops 0 0\n"), "1:31: expected an integer, got 'nan'");
  EXPECT_EQ(parse_error("map m value linear resolution 1e10 stops 0 0\n"), "1:31: expected an integer, got '1e10'");
  EXPECT_EQ(parse_error("%0 = silhouette\nlayer 'l' (-1:5): %0 color_map grey blend normal opacity 1\n"),
            "2:12: expected a line or column, got '-1'");
  EXPECT_EQ(parse_error("style 'a\\xZZ'\n"), "1:9: bad \\x escape (two hex digits)");
  EXPECT_EQ(parse_error("style 'a\\x4'\n"), "1:9: bad \\x escape (two hex digits)");
}

TEST(IrText, SpansAreReadFromTheirComments) {
  ir::Module m = parse_ir("%0 = silhouette                     ; 9:58\n"
                          "layer 'l' (3:5): %0 color_map grey blend normal opacity 1\n");
  EXPECT_EQ(m.nodes[0].span.line, 9u);
  EXPECT_EQ(m.nodes[0].span.column, 58u);
  EXPECT_EQ(m.layers[0].span.line, 3u);
}

// Transform tests written as IR: the declarations a transform needs (here a map to fold) are
// part of the text, so no style is involved.
struct IrPass {
  explicit IrPass(const std::string& text) : module(parse_ir(text)), maps(module, diags), ctx{maps} {}
  std::string show(const ir::Module& m) {
    EXPECT_EQ(ir::verify(m), "");
    return ir_text(m);
  }
  ir::Module module;
  Diagnostics diags;
  MapTable maps;
  TransformContext ctx;
};

const std::string kDecls =
    "style 't'\n"
    "light key direction 0 0 1 intensity 1\n"
    "param curvature_scale 1\n"
    "map toon value constant resolution 256 stops 0 0, 0.5 0, 0.5 1, 1 1\n"
    "map ident value linear resolution 256 stops 0 0, 1 1\n"
    "map warm color linear resolution 256 stops 0 (0, 0, 0, 1), 1 (1, 1, 1, 1)\n"
    "noise grain gradient frequency 4 octaves 1 lacunarity 2 gain 0.5 amplitude 1 regularity 0.5 seed 0\n";

TEST(IrTransforms, FoldConstantsLooksUpAMapOfAConstant) {
  IrPass p(kDecls +
           "%0 = const 0.75\n"
           "%1 = map %0, toon\n"
           "%2 = silhouette\n"
           "%3 = multiply %1, %2\n"
           "layer 'l': %3 color_map warm blend normal opacity 1\n");
  EXPECT_EQ(p.show(fold_constants(p.module, p.ctx)),
            "%0 = const 0.75\n"
            "%1 = const 1\n"
            "%2 = silhouette\n"
            "layer 'l': %2 color_map warm blend normal opacity 1\n");
}

TEST(IrTransforms, RemoveIdentityMapsForwardsTheOperand) {
  IrPass p(kDecls +
           "%0 = diffuse key\n"
           "%1 = map %0, ident\n"
           "%2 = map %1, toon\n"
           "layer 'l': %2 color_map grey blend normal opacity 1\n");
  EXPECT_EQ(p.show(remove_identity_maps(p.module, p.ctx)),
            "%0 = diffuse key\n"
            "%1 = map %0, toon\n"
            "layer 'l': %1 color_map grey blend normal opacity 1\n");
}

TEST(IrTransforms, CseMergesCommutedProductsAndEqualNoises) {
  IrPass p(kDecls +
           "%0 = diffuse key\n"
           "%1 = noise grain\n"
           "%2 = offset %0, %1, scale 0.5\n"
           "%3 = noise grain\n"
           "%4 = offset %0, %3, scale 0.5\n"
           "%5 = multiply %2, %4\n"
           "%6 = multiply %4, %2\n"
           "layer 'a': %5 color_map grey blend normal opacity 1\n"
           "layer 'b': %6 color_map grey blend screen opacity 0.5\n");
  EXPECT_EQ(p.show(eliminate_common_subexpressions(p.module)),
            "%0 = diffuse key\n"
            "%1 = noise grain\n"
            "%2 = offset %0, %1, scale 0.5\n"
            "%3 = multiply %2, %2\n"
            "layer 'a': %3 color_map grey blend normal opacity 1\n"
            "layer 'b': %3 color_map grey blend screen opacity 0.5\n");
}

TEST(IrTransforms, DeadCodeDropsLayersUnderAnOpaqueOneAndTheirNodes) {
  IrPass p(kDecls +
           "%0 = curvature\n"
           "%1 = diffuse key\n"
           "layer 'under': %0 color_map grey blend normal opacity 1\n"
           "layer 'over': %1 color_map warm blend normal opacity 1\n");
  EXPECT_EQ(p.show(eliminate_dead_code(p.module, p.ctx)),
            "%0 = diffuse key\n"
            "layer 'over': %0 color_map warm blend normal opacity 1\n");
}

// A transform that creates a map appends it to its module and registers it with the MapTable,
// which bakes it on demand like the style's own (transforms/transform.h).
TEST(IrTransforms, AMapATransformCreatesIsBakedOnDemand) {
  IrPass p(kDecls + "%0 = silhouette\nlayer 'l': %0 color_map grey blend normal opacity 1\n");
  Map created;
  created.name = "half";
  created.resolution = 16;
  created.stops = {MapStop{0, {0.5, 0.5, 0.5, 1}, {}}, MapStop{1, {0.5, 0.5, 0.5, 1}, {}}};
  const int index = p.maps.add(created);
  EXPECT_EQ(index, static_cast<int>(p.module.maps.size()));
  const BakedMap* baked = p.maps.baked(index);
  ASSERT_NE(baked, nullptr);
  EXPECT_EQ(baked->resolution(), 16);
  EXPECT_NEAR((*p.maps.quantized(index))[7][0], 128 / 255.0, 1e-12);
  EXPECT_NE(p.maps.baked(0), nullptr) << "the module's own maps are still there";
}

TEST(IrTransforms, DeclarationsSurviveEveryTransform) {
  IrPass p(kDecls + "%0 = silhouette\nlayer 'l': %0 color_map grey blend normal opacity 1\n");
  const ir::Module out = optimize(p.module, p.ctx);
  EXPECT_EQ(out.maps.size(), 3u);
  EXPECT_EQ(out.noises.size(), 1u);
  EXPECT_EQ(out.lights.size(), 1u);
  EXPECT_EQ(ir::print(out, false).substr(0, kDecls.size()), kDecls);
}

}  // namespace
}  // namespace stylc::test
