#pragma once
// What a fragment shader's SPIR-V declares, read with SPIRV-Cross's reflection: its descriptor
// bindings, its uniform block's layout and its colour outputs. The plan checks a manifest's
// claims against it before any Vulkan object is made (a hand-edited manifest must not become
// a descriptor that does not match its shader).
#include <cstdint>
#include <string>
#include <vector>

namespace stylrun {

struct ShaderBinding {
  enum class Kind { uniform_buffer, sampled_image, other };
  Kind kind = Kind::other;
  uint32_t set = 0, binding = 0;
  std::string name;
};

struct ShaderUniformMember {
  std::string name;
  uint32_t offset = 0, size = 0;
};

// A stage input or output: its location, name ("" when stripped) and type.
struct ShaderVariable {
  uint32_t location = 0;
  std::string name;
  bool is_float = false;   // 32-bit float components
  uint32_t vecsize = 1;    // components per column
  uint32_t columns = 1;    // > 1: a matrix
  bool array = false;
  std::string type_name() const;  // "float", "vec3", "mat4", "int vec2[]", ...
};

struct ShaderInterface {
  std::vector<ShaderBinding> bindings;
  // The uniform block (stylc emits at most one): its declared size and members.
  uint32_t uniform_block_size = 0;
  std::vector<ShaderUniformMember> uniform_members;
  std::vector<ShaderVariable> outputs;
  std::vector<ShaderVariable> inputs;  // the varyings a mesh pass reads
};

// Throws stylrun::Error (starting with `what`) when SPIRV-Cross cannot parse the module.
ShaderInterface reflect_fragment_shader(const std::vector<uint32_t>& spirv, const std::string& what);

}  // namespace stylrun
