#include "emit/template_library.h"

#include <gtest/gtest.h>

namespace stylc {

TEST(TemplateLibrary, RenderReplacesEveryPlaceholder) {
  EXPECT_EQ(render("a {{x}} b {{y}}{{x}}", {{"x", "1"}, {"y", "2"}}), "a 1 b 21");
  EXPECT_THROW(render("{{missing}}", {}), TemplateError);
  EXPECT_THROW(render("{{open", {}), TemplateError);
}

TEST(TemplateLibrary, FunctionsComeWithTheirRequirementsOnceInOrder) {
  std::vector<std::pair<std::string_view, std::string_view>> files = {
      {"lib/a.glsl", "// requires: b c\nA\n"},
      {"lib/b.glsl", "// requires: c\nB\n"},
      {"lib/c.glsl", "C\n"},
      {"lib/c_fast.glsl", "CF\n"},
      {"nodes.glsl", "// comment\n@x: f({{a}})\n"},
  };
  TemplateLibrary lib(files);
  EXPECT_EQ(lib.functions({"a"}), "\nC\n\nB\n\nA\n");
  EXPECT_EQ(lib.functions({"a"}, {{"c", "c_fast"}}), "\nCF\n\nB\n\nA\n");
  EXPECT_EQ(lib.node("x"), "f({{a}})");
  EXPECT_THROW(lib.node("y"), TemplateError);
  EXPECT_THROW(lib.functions({"nope"}), TemplateError);
}

TEST(TemplateLibrary, CyclesAreCaught) {
  std::vector<std::pair<std::string_view, std::string_view>> files = {{"lib/a.glsl", "// requires: b\n"},
                                                                      {"lib/b.glsl", "// requires: a\n"}};
  EXPECT_THROW(TemplateLibrary(files).functions({"a"}), TemplateError);
}

TEST(TemplateLibrary, EmbeddedLibraryHasEveryNodeTheWriterUses) {
  TemplateLibrary lib;
  for (const char* n : {"const", "diffuse", "specular", "silhouette", "curvature", "thickness", "noise_gradient", "noise_cellular", "invert",
                        "map_linear", "map_nearest", "offset", "color_linear", "color_nearest", "color_grey",
                        "layer_normal", "layer_blend", "input_size", "input_normal", "input_coverage", "input_n",
                        "input_depth", "input_back_depth", "input_position", "input_v", "debug_view"})
    EXPECT_NO_THROW(lib.node(n)) << n;
  EXPECT_NO_THROW(lib.file("fragment.glsl"));
}

}  // namespace stylc
