#include "stylc/spirv.h"

#include <gtest/gtest.h>

namespace stylc {

TEST(Spirv, CompilesValidatesAndOptimizes) {
  const std::string glsl =
      "#version 450\n"
      "layout(location = 0) out vec4 o;\n"
      "void main() { float a = 0.5; float b = a * 2.0; o = vec4(b, a, 0.0, 1.0); }\n";
  std::string log;
  auto words = compile_glsl_fragment(glsl, log);
  ASSERT_TRUE(words) << log;
  EXPECT_EQ((*words)[0], 0x07230203u);
  EXPECT_EQ(validate_spirv(*words), "");
  auto opt = optimize_spirv(*words, log);
  ASSERT_TRUE(opt);
  EXPECT_EQ(validate_spirv(*opt), "");
  EXPECT_LT(spirv_instruction_count(*opt), spirv_instruction_count(*words));
}

TEST(Spirv, RejectsBrokenGlslAndInvalidModules) {
  std::string log;
  EXPECT_FALSE(compile_glsl_fragment("#version 450\nvoid main() { undefined_thing(); }\n", log));
  EXPECT_NE(log.find("undefined_thing"), std::string::npos);
  std::vector<uint32_t> junk = {0x07230203u, 0x00010000u, 0, 10, 0, 0xFFFFFFFFu};
  EXPECT_NE(validate_spirv(junk), "");
}

}  // namespace stylc
