#pragma once
// The forward variant's vertex-to-fragment interface (docs/forward.md): what an engine's vertex
// stage writes for stylc's mesh passes. One table, so that the writers, the manifest and the
// runtime's vertex shader (runtime/shaders/forward.vert) agree on names and locations.
#include <string>
#include <vector>

#include "stylc/artifacts.h"
#include "stylc/requirements.h"

namespace stylc {

struct Varying {
  const char* name;      // the GLSL name; GL and ESSL match varyings by it
  int location;          // Vulkan, HLSL (TEXCOORDn) and MSL (user(locnN))
  const char* type;
  const char* meaning;
};

const Varying& varying(VaryingId id);

// What a material evaluating `style` reads, and what a surface prepass writing `channels` reads.
std::vector<VaryingId> material_varyings(const Requirements& style);
std::vector<VaryingId> surface_varyings(const std::vector<GBuffer>& channels);

// `layout(location = N) in TYPE NAME;` for each, with its meaning as a comment.
std::string varying_declarations(const std::vector<VaryingId>& ids);

}  // namespace stylc
