#pragma once
// What a target writes, where it has a choice (docs/targets.md). Its own header so that the
// back ends read it without the driver's API (stylc/compiler.h).

namespace stylc {

struct TargetOptions {
  int hlsl_shader_model = 60;  // hlsl: 60 (6.0, the default) or 51 (5.1, Direct3D 12 with fxc)
};

}  // namespace stylc
