#include "backend/cross_compile.h"

#include <spirv_cross_c.h>

#include <memory>

#include "stylc/spirv.h"

namespace stylc {
namespace {

struct ContextDeleter {
  void operator()(spvc_context c) const { spvc_context_destroy(c); }
};

spvc_backend backend_of(CrossTarget::Language l) {
  switch (l) {
    case CrossTarget::Language::glsl: return SPVC_BACKEND_GLSL;
    case CrossTarget::Language::hlsl: return SPVC_BACKEND_HLSL;
    case CrossTarget::Language::msl: return SPVC_BACKEND_MSL;
  }
  return SPVC_BACKEND_NONE;
}

}  // namespace

bool cross_compile(const PassArtifact& pass, const CrossTarget& target, std::string& source, std::string& error) {
  spvc_context raw = nullptr;
  if (spvc_context_create(&raw) != SPVC_SUCCESS) {
    error = "cannot create a SPIRV-Cross context";
    return false;
  }
  std::unique_ptr<spvc_context_s, ContextDeleter> context(raw);
  const auto failed = [&](const char* what) {
    error = std::string(what) + ": " + spvc_context_get_last_error_string(raw);
    return false;
  };
  // The target's row order as the default of its specialization constant, set in the SPIR-V (this
  // SPIRV-Cross's C API reads constants but cannot set them); still overridable: GLSL gets
  // SPIRV_CROSS_CONSTANT_ID_0, MSL a function constant, HLSL a macro.
  std::vector<uint32_t> words = pass.spirv;
  if (target.rows_down != 1) {
    std::string log;
    auto set = set_spec_constant_defaults(words, {{0u, std::to_string(target.rows_down)}}, log);
    if (!set) {
      error = "cannot set STYLC_ROWS_DOWN: " + log;
      return false;
    }
    words = std::move(*set);
  }
  spvc_parsed_ir ir = nullptr;
  spvc_compiler compiler = nullptr;
  if (spvc_context_parse_spirv(raw, words.data(), words.size(), &ir) != SPVC_SUCCESS) return failed("parse");
  if (spvc_context_create_compiler(raw, backend_of(target.language), ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler) !=
      SPVC_SUCCESS)
    return failed("create compiler");

  // The manifest's names on every resource, found by binding number (-O may strip names).
  spvc_resources resources = nullptr;
  if (spvc_compiler_create_shader_resources(compiler, &resources) != SPVC_SUCCESS) return failed("reflect");
  for (spvc_resource_type type : {SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, SPVC_RESOURCE_TYPE_SAMPLED_IMAGE}) {
    const spvc_reflected_resource* list = nullptr;
    size_t count = 0;
    spvc_resources_get_resource_list_for_type(resources, type, &list, &count);
    for (size_t i = 0; i < count; ++i) {
      const unsigned binding = spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationBinding);
      for (const Binding& b : pass.resources.bindings) {
        if (b.binding != static_cast<int>(binding)) continue;
        if (type == SPVC_RESOURCE_TYPE_UNIFORM_BUFFER && pass.resources.uniforms) {
          // The block's type carries the block name; the variable is the instance.
          spvc_compiler_set_name(compiler, list[i].base_type_id, pass.resources.uniforms->name.c_str());
        } else {
          spvc_compiler_set_name(compiler, list[i].id, b.glsl_name.c_str());
        }
      }
      if (target.language == CrossTarget::Language::msl) {
        // Stable Metal indices: the Vulkan binding number, in each of Metal's index spaces.
        spvc_msl_resource_binding msl;
        spvc_msl_resource_binding_init(&msl);
        msl.stage = SpvExecutionModelFragment;
        msl.desc_set = 0;
        msl.binding = binding;
        msl.msl_buffer = msl.msl_texture = msl.msl_sampler = binding;
        if (spvc_compiler_msl_add_resource_binding(compiler, &msl) != SPVC_SUCCESS) return failed("MSL binding");
      }
    }
  }

  spvc_compiler_options options = nullptr;
  if (spvc_compiler_create_compiler_options(compiler, &options) != SPVC_SUCCESS) return failed("options");
  switch (target.language) {
    case CrossTarget::Language::glsl:
      spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_GLSL_VERSION, static_cast<unsigned>(target.glsl_version));
      spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_ES, target.es);
      // GL 3.3 and ES 3.0 bind by name: no layout(binding = N), which they do not have.
      spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_ENABLE_420PACK_EXTENSION, false);
      spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_ES_DEFAULT_FLOAT_PRECISION_HIGHP, true);
      spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_ES_DEFAULT_INT_PRECISION_HIGHP, true);
      break;
    case CrossTarget::Language::hlsl:
      spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_HLSL_SHADER_MODEL, static_cast<unsigned>(target.hlsl_shader_model));
      break;
    case CrossTarget::Language::msl:
      spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_VERSION, static_cast<unsigned>(target.msl_version));
      break;
  }
  if (spvc_compiler_install_compiler_options(compiler, options) != SPVC_SUCCESS) return failed("install options");
  const char* text = nullptr;
  if (spvc_compiler_compile(compiler, &text) != SPVC_SUCCESS) return failed("compile");
  source = text;
  return true;
}

}  // namespace stylc
