#pragma once
// Vulkan's binding model (descriptor set and binding), shared by the targets that run on Vulkan.
#include "backend/target.h"

namespace stylc {

inline BindingSlot vulkan_slot(const Binding& b) { return {{"set", b.set}, {"binding", b.binding}}; }

}  // namespace stylc
