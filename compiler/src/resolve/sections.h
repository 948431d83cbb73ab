#pragma once
// The resolver, one function per top-level section. Order matters: layers refer to lights, maps
// and noises, so those are resolved first.
#include "resolve/context.h"

namespace stylc {

inline constexpr size_t kMaxLights = 16;
inline constexpr size_t kMaxMaps = 256;
inline constexpr size_t kMaxNoises = 64;
inline constexpr size_t kMaxLayers = 64;
inline constexpr size_t kMaxPaintOps = 32;
inline constexpr size_t kMaxStops = 4096;
inline constexpr int kMaxMapResolution = 16384;

void resolve_lights(ResolveContext& ctx, const SNode& node);
void resolve_params(ResolveContext& ctx, const SNode& node);
void resolve_maps(ResolveContext& ctx, const SNode& node);
void resolve_noise(ResolveContext& ctx, const SNode& node);
void resolve_quality(ResolveContext& ctx, const SNode& node);
void resolve_layers(ResolveContext& ctx, const SNode& node);

}  // namespace stylc
