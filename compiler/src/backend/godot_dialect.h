#pragma once
// GLSL ES 3.00 from SPIRV-Cross (one flat main, backend/godot_target.cpp) rewritten as a Godot 3
// spatial shader. Godot's shading language reads like GLSL ES but has no uniform blocks, no
// globals `in`/`out`, no preprocessor, no structs and (in 3.2) no `u` suffix on literals, and its
// built-ins (NORMAL, VERTEX, FRAGCOORD) exist only inside fragment(). So the cross-compiled
// main becomes `stylc_fragment(...)`, taking each varying and the fragment coordinate as a
// parameter and giving the colour as an `out` one, and fragment() calls it with Godot's values.
#include <string>
#include <vector>

#include "stylc/std140.h"

namespace stylc {

struct GodotShaderInput {
  std::string essl;                 // SPIRV-Cross's output: no functions but main, no structs
  const BlockLayout* uniforms = nullptr;  // the block's members, in order, or null
};

// Where each forward varying comes from in Godot (docs/integration.md); empty for an unknown name.
std::string godot_varying_source(const std::string& varying_name);

// The shader text, or "" with `error` set when the input has a construct the rewrite does not
// know (an internal error: the target refuses to write what Godot might misread).
std::string to_godot_shader(const GodotShaderInput& in, std::string& error);

}  // namespace stylc
