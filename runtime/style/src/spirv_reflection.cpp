#include "spirv_reflection.h"

#include <spirv_cross_c.h>

#include <memory>

#include "stylrun/error.h"

namespace stylrun {
namespace {

struct ContextDeleter {
  void operator()(spvc_context c) const { spvc_context_destroy(c); }
};

}  // namespace

std::string ShaderVariable::type_name() const {
  std::string base = is_float ? "" : "non-float ";
  if (columns > 1) base += "mat" + std::to_string(columns) + (vecsize == columns ? "" : "x" + std::to_string(vecsize));
  else base += vecsize == 1 ? "float" : "vec" + std::to_string(vecsize);
  return base + (array ? "[]" : "");
}

ShaderInterface reflect_fragment_shader(const std::vector<uint32_t>& spirv, const std::string& what) {
  spvc_context raw = nullptr;
  if (spvc_context_create(&raw) != SPVC_SUCCESS) throw Error(what + ": cannot start SPIR-V reflection");
  std::unique_ptr<spvc_context_s, ContextDeleter> context(raw);
  spvc_parsed_ir ir = nullptr;
  spvc_compiler compiler = nullptr;
  spvc_resources resources = nullptr;
  if (spvc_context_parse_spirv(raw, spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS ||
      spvc_context_create_compiler(raw, SPVC_BACKEND_NONE, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler) != SPVC_SUCCESS ||
      spvc_compiler_create_shader_resources(compiler, &resources) != SPVC_SUCCESS) {
    throw Error(what + ": SPIR-V reflection failed: " + spvc_context_get_last_error_string(raw));
  }
  ShaderInterface out;
  const auto list = [&](spvc_resource_type type, auto&& fn) {
    const spvc_reflected_resource* items = nullptr;
    size_t count = 0;
    spvc_resources_get_resource_list_for_type(resources, type, &items, &count);
    for (size_t i = 0; i < count; ++i) fn(items[i]);
  };
  const auto binding = [&](const spvc_reflected_resource& r, ShaderBinding::Kind kind) {
    out.bindings.push_back({kind, spvc_compiler_get_decoration(compiler, r.id, SpvDecorationDescriptorSet),
                            spvc_compiler_get_decoration(compiler, r.id, SpvDecorationBinding), r.name ? r.name : ""});
  };
  list(SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, [&](const spvc_reflected_resource& r) {
    binding(r, ShaderBinding::Kind::uniform_buffer);
    const spvc_type type = spvc_compiler_get_type_handle(compiler, r.base_type_id);
    size_t size = 0;
    spvc_compiler_get_declared_struct_size(compiler, type, &size);
    out.uniform_block_size = static_cast<uint32_t>(size);
    for (unsigned m = 0; m < spvc_type_get_num_member_types(type); ++m) {
      unsigned offset = 0;
      size_t member_size = 0;
      spvc_compiler_type_struct_member_offset(compiler, type, m, &offset);
      spvc_compiler_get_declared_struct_member_size(compiler, type, m, &member_size);
      const char* name = spvc_compiler_get_member_name(compiler, r.base_type_id, m);
      out.uniform_members.push_back({name ? name : "", offset, static_cast<uint32_t>(member_size)});
    }
  });
  list(SPVC_RESOURCE_TYPE_SAMPLED_IMAGE, [&](const spvc_reflected_resource& r) { binding(r, ShaderBinding::Kind::sampled_image); });
  for (spvc_resource_type other : {SPVC_RESOURCE_TYPE_STORAGE_BUFFER, SPVC_RESOURCE_TYPE_STORAGE_IMAGE, SPVC_RESOURCE_TYPE_SEPARATE_IMAGE,
                                   SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, SPVC_RESOURCE_TYPE_SUBPASS_INPUT,
                                   SPVC_RESOURCE_TYPE_PUSH_CONSTANT, SPVC_RESOURCE_TYPE_ATOMIC_COUNTER})
    list(other, [&](const spvc_reflected_resource& r) { binding(r, ShaderBinding::Kind::other); });
  const auto variable = [&](const spvc_reflected_resource& r) {
    const spvc_type type = spvc_compiler_get_type_handle(compiler, r.type_id);
    ShaderVariable v;
    v.location = spvc_compiler_get_decoration(compiler, r.id, SpvDecorationLocation);
    v.name = r.name ? r.name : "";
    v.is_float = spvc_type_get_basetype(type) == SPVC_BASETYPE_FP32;
    v.vecsize = spvc_type_get_vector_size(type);
    v.columns = spvc_type_get_columns(type);
    v.array = spvc_type_get_num_array_dimensions(type) > 0;
    return v;
  };
  list(SPVC_RESOURCE_TYPE_STAGE_OUTPUT, [&](const spvc_reflected_resource& r) { out.outputs.push_back(variable(r)); });
  list(SPVC_RESOURCE_TYPE_STAGE_INPUT, [&](const spvc_reflected_resource& r) { out.inputs.push_back(variable(r)); });
  return out;
}

}  // namespace stylrun
