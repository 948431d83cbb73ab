#pragma once
// OpenGL's binding model, shared by the GLSL 330 and ESSL 300 targets: neither language has
// layout(binding = N), so an engine finds each resource by the name the manifest gives (the
// cross-compile keeps it) and binds it to the unit or binding point listed here:
// glUniformBlockBinding(program, glGetUniformBlockIndex(program, name), binding_point) and
// glUniform1i(glGetUniformLocation(program, name), unit). The numbers are the Vulkan binding
// numbers, so they are stable across targets, runs and versions.
#include "backend/target.h"

namespace stylc {

inline BindingSlot gl_slot(const Binding& b) {
  if (b.type == Binding::Type::UniformBuffer) return {{"binding_point", b.binding}};
  return {{"unit", b.binding}};
}

}  // namespace stylc
