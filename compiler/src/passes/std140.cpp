#include "stylc/std140.h"

#include <algorithm>

namespace stylc {
namespace {

struct Shape {
  int align;
  int size;
};

Shape shape(GlslType t) {
  switch (t) {
    case GlslType::Float:
    case GlslType::Int: return {4, 4};
    case GlslType::Vec2: return {8, 8};
    case GlslType::Vec3: return {16, 12};  // aligned like a vec4, but a scalar may follow in its 4th slot
    case GlslType::Vec4: return {16, 16};
    case GlslType::Mat4: return {16, 64};  // four vec4 columns
  }
  return {4, 4};
}

int round_up(int v, int a) { return (v + a - 1) / a * a; }

}  // namespace

const char* glsl_type_name(GlslType t) {
  switch (t) {
    case GlslType::Float: return "float";
    case GlslType::Int: return "int";
    case GlslType::Vec2: return "vec2";
    case GlslType::Vec3: return "vec3";
    case GlslType::Vec4: return "vec4";
    case GlslType::Mat4: return "mat4";
  }
  return "?";
}

BlockLayout layout_std140(std::vector<BlockMember> members) {
  BlockLayout out;
  int offset = 0;
  for (auto& m : members) {
    Shape s = shape(m.type);
    if (m.array > 0) {
      // Array elements are aligned and strided like vec4s, whatever their type.
      int stride = round_up(s.size, 16);
      offset = round_up(offset, 16);
      m.offset = offset;
      m.size = stride * m.array;
      offset += m.size;
      // A member after an array starts at the next vec4 boundary (the array's size is a multiple of 16).
    } else {
      offset = round_up(offset, s.align);
      m.offset = offset;
      m.size = s.size;
      offset += s.size;
    }
  }
  out.size = round_up(offset, 16);
  out.members = std::move(members);
  return out;
}

}  // namespace stylc
