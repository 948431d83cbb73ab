#pragma once
// How a compiled style meets the engine (docs/forward.md). Its own header so that the pass graph
// reads it without the driver's API (stylc/compiler.h).

namespace stylc {

// Deferred: full-screen passes over a G-buffer the engine renders. Forward: a material drawn with
// the mesh, reading interpolated surface values; what it needs from neighbouring pixels or from
// other surfaces comes from the prepasses it emits.
enum class ShadingMode { Deferred, Forward };

inline const char* shading_mode_name(ShadingMode mode) { return mode == ShadingMode::Forward ? "forward" : "deferred"; }

}  // namespace stylc
