#include "stylc/spirv.h"

#include <gtest/gtest.h>

#include <spirv-tools/libspirv.hpp>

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

// The validator, spirv-opt's included, runs without friendly names (issue #26): glslang names the
// argument temporary of every call "param", and SPIRV-Tools' FriendlyNameMapper made thousands of
// them unique one probe (param_1, param_2, ...) at a time, quadratic: 100 of the 105 s of a
// 64-layer compile. Its messages name ids by number then ('3[%3]', not '3[%param_0]').
TEST(Spirv, ValidationNamesNoTemporaries) {
  const std::string text = R"(
      OpCapability Shader
      OpMemoryModel Logical GLSL450
      OpEntryPoint Fragment %main "main"
      OpExecutionMode %main OriginUpperLeft
      OpName %a "param"
      OpName %b "param"
%void = OpTypeVoid
%fn = OpTypeFunction %void
%float = OpTypeFloat 32
%int = OpTypeInt 32 1
%one = OpConstant %int 1
%pf = OpTypePointer Function %float
%main = OpFunction %void None %fn
%entry = OpLabel
%a = OpVariable %pf Function
%b = OpVariable %pf Function
      OpStore %b %one
      OpReturn
      OpFunctionEnd
)";
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::vector<uint32_t> words;
  ASSERT_TRUE(tools.Assemble(text, &words));
  // The message's own line; the disassembled instruction quoted after it is named, but only
  // for an invalid module, once.
  const auto first_line = [](const std::string& s) { return s.substr(0, s.find('\n')); };
  const std::string bad = first_line(validate_spirv(words));
  EXPECT_NE(bad.find("OpStore Pointer <id> '3[%3]'s type does not match Object <id> '8[%8]'s type"), std::string::npos)
      << bad;
  std::string log;
  EXPECT_FALSE(optimize_spirv(words, log));
  EXPECT_NE(first_line(log).find("'3[%3]'"), std::string::npos) << log;
}

}  // namespace stylc
