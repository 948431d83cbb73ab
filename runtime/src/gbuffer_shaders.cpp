#include "gbuffer_shaders.h"

#include <iterator>

#include "stylrun/error.h"

namespace stylrun {
namespace {

struct ShaderVariant {
  uint32_t mask;
  const uint32_t* vert;
  size_t vert_words;
  const uint32_t* frag;
  size_t frag_words;
};

#include "stylrun_shaders/gbuffer_variants.inc"

}  // namespace

GBufferShaders gbuffer_shaders(uint32_t front_mask) {
  for (const ShaderVariant& v : kVariants) {
    if (v.mask == front_mask) return {{v.vert, v.vert_words}, {v.frag, v.frag_words}};
  }
  throw Error("no G-buffer shader variant for channel mask " + std::to_string(front_mask));
}

}  // namespace stylrun
