#pragma once
// std140 layout (GLSL 4.50 spec, sec. 7.6.2.2), for the uniform block and the manifest that
// tells engines where each member lives.
#include <string>
#include <vector>

namespace stylc {

enum class GlslType { Float, Int, Vec2, Vec3, Vec4, Mat4 };
const char* glsl_type_name(GlslType t);

struct BlockMember {
  std::string name;
  GlslType type = GlslType::Float;
  int array = 0;  // 0: not an array
  int offset = 0;
  int size = 0;   // bytes the member spans (arrays: count * stride)
};

struct BlockLayout {
  std::vector<BlockMember> members;
  int size = 0;  // rounded up to 16, the block's base alignment
};

// Members in declaration order; offsets and sizes are filled in.
BlockLayout layout_std140(std::vector<BlockMember> members);

}  // namespace stylc
