#pragma once
// One checked pass's SPIR-V turned into another shading language by SPIRV-Cross (its C API,
// Debian libspirv-cross-c-shared-dev), with every option set explicitly: SPIRV-Cross's defaults
// (HLSL shader model 3.0, MSL 1.2, mediump floats in ESSL) are not what any engine wants.
// Resource names are set from the pass's resource plan before compiling, so that the targets
// that bind by name (GLSL 330, ESSL 300) keep the manifest's names whatever the SPIR-V carries.
#include <string>

#include "stylc/artifacts.h"

namespace stylc {

struct CrossTarget {
  enum class Language { glsl, hlsl, msl } language = Language::glsl;
  int glsl_version = 330;  // glsl: 330 (core) or 300 (with es)
  bool es = false;
  int hlsl_shader_model = 60;  // 50, 51, 60 ...
  int msl_version = 20100;     // SPVC_MAKE_MSL_VERSION(2, 1, 0)
  // The default of STYLC_ROWS_DOWN (templates/lib/screen_rows.glsl, constant_id 0): -1 for
  // OpenGL's bottom-up rows, 1 for everyone else.
  int rows_down = 1;
};

// False with `error` set when SPIRV-Cross refuses the module (a stylc bug: every target takes
// every pass).
bool cross_compile(const PassArtifact& pass, const CrossTarget& target, std::string& source, std::string& error);

}  // namespace stylc
