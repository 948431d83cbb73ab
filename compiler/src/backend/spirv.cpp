#include "stylc/spirv.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

namespace stylc {
namespace {

// glslang needs one process-wide initialization; FinalizeProcess is left to process exit so that
// concurrent compilations in one process (the runtime, tests) never race it.
void init_glslang() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

constexpr spv_target_env kEnv = SPV_ENV_VULKAN_1_0;

// Without friendly names. SPIRV-Tools' FriendlyNameMapper makes each repeated OpName unique by
// trying NAME_1, NAME_2, ... in turn, quadratic in the repeats, and glslang names the argument
// temporary of every call "param": thousands of them in a 64-layer style, where naming them took
// 100 of the compile's 105 s (issue #26). Messages name ids (%123) instead; they only ever
// report a stylc bug. The module keeps its names: SPIRV-Cross writes them into the targets.
spvtools::ValidatorOptions validator_options() {
  spvtools::ValidatorOptions options;
  options.SetFriendlyNames(false);
  return options;
}

}  // namespace

std::optional<std::vector<uint32_t>> compile_glsl_fragment(const std::string& glsl, std::string& log) {
  init_glslang();
  glslang::TShader shader(EShLangFragment);
  const char* text = glsl.c_str();
  const char* name = "stylc-generated.frag";
  shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangFragment, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const EShMessages messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    log = shader.getInfoLog();
    return std::nullopt;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    log = program.getInfoLog();
    return std::nullopt;
  }
  std::vector<uint32_t> words;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.validate = false;  // SPIRV-Tools validates below, with its own messages
  glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), words, &logger, &options);
  log = logger.getAllMessages();
  return words;
}

std::string check_gl_fragment(const std::string& source, int version, bool es) {
  init_glslang();
  glslang::TShader shader(EShLangFragment);
  const char* text = source.c_str();
  const char* name = es ? "stylc-cross.es.frag" : "stylc-cross.frag";
  shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  // No client: plain OpenGL / ES semantics, as a driver's front end applies them.
  if (!shader.parse(GetDefaultResources(), version, es ? EEsProfile : ECoreProfile, false, false, EShMsgDefault))
    return shader.getInfoLog();
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(EShMsgDefault)) return program.getInfoLog();
  return {};
}

std::string check_hlsl_fragment(const std::string& source) {
  init_glslang();
  glslang::TShader shader(EShLangFragment);
  const char* text = source.c_str();
  const char* name = "stylc-cross.hlsl";
  shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  shader.setEntryPoint("main");
  shader.setEnvInput(glslang::EShSourceHlsl, EShLangFragment, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const EShMessages messages = static_cast<EShMessages>(EShMsgReadHlsl | EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 100, false, messages)) return shader.getInfoLog();
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) return program.getInfoLog();
  std::vector<uint32_t> words;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), words, &logger);
  if (words.empty()) return "glslang wrote no SPIR-V: " + logger.getAllMessages();
  return validate_spirv(words);
}

std::string validate_spirv(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(kEnv);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* msg) {
    messages += "spirv-val: " + std::string(msg) + " (word " + std::to_string(pos.index) + ")\n";
  });
  if (tools.Validate(words.data(), words.size(), validator_options())) return {};
  return messages.empty() ? "spirv-val: invalid module\n" : messages;
}

namespace {

// One spirv-opt run: the passes `add` registers, messages appended to `log`.
template <typename Register>
std::optional<std::vector<uint32_t>> run_optimizer(const std::vector<uint32_t>& words, std::string& log, Register add) {
  spvtools::Optimizer opt(kEnv);
  opt.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* msg) {
    log += "spirv-opt: " + std::string(msg) + "\n";
  });
  add(opt);
  spvtools::OptimizerOptions options;  // spirv-opt validates its input first
  options.set_validator_options(validator_options());
  std::vector<uint32_t> out;
  if (!opt.Run(words.data(), words.size(), &out, options)) return std::nullopt;
  return out;
}

}  // namespace

std::optional<std::vector<uint32_t>> optimize_spirv(const std::vector<uint32_t>& words, std::string& log) {
  return run_optimizer(words, log, [](spvtools::Optimizer& opt) { opt.RegisterPerformancePasses(); });
}

std::optional<std::vector<uint32_t>> set_spec_constant_defaults(const std::vector<uint32_t>& words,
                                                                 const std::unordered_map<uint32_t, std::string>& values,
                                                                 std::string& log) {
  return run_optimizer(words, log, [&](spvtools::Optimizer& opt) {
    opt.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(values));
  });
}

std::optional<std::vector<uint32_t>> flatten_spirv(const std::vector<uint32_t>& words,
                                                   const std::unordered_map<uint32_t, std::string>& spec_values,
                                                   std::string& log) {
  // Constants first, so no specialization constant (a preprocessor macro in the cross-compiled
  // text) is left; then every call inlined and every local struct split into its members. No SSA
  // rewrite of loop variables: SPIRV-Cross would turn their phis into for-loops with comma
  // expressions, which Godot 3's shading language does not parse.
  return run_optimizer(words, log, [&](spvtools::Optimizer& opt) {
    opt.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(spec_values))
        .RegisterPass(spvtools::CreateFreezeSpecConstantValuePass())
        .RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass())
        .RegisterPass(spvtools::CreateInlineExhaustivePass())
        .RegisterPass(spvtools::CreateLocalSingleStoreElimPass())
        .RegisterPass(spvtools::CreateScalarReplacementPass(0))
        .RegisterPass(spvtools::CreateLocalSingleStoreElimPass())
        .RegisterPass(spvtools::CreateInsertExtractElimPass())
        .RegisterPass(spvtools::CreateAggressiveDCEPass());
  });
}

std::string disassemble_spirv(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(kEnv);
  std::string text;
  tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES);
  return text;
}

size_t spirv_instruction_count(const std::vector<uint32_t>& words) {
  size_t count = 0;
  for (size_t i = 5; i < words.size();) {  // 5 header words
    const uint32_t length = words[i] >> 16;
    if (length == 0) break;
    ++count;
    i += length;
  }
  return count;
}

}  // namespace stylc
