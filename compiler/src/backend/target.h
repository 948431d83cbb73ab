#pragma once
// The back-end interface. Every pass is written once as GLSL 450 for Vulkan, compiled to SPIR-V
// and validated (backend/spirv.cpp); a target turns that checked pass into the file an engine
// loads and says how the engine binds each resource. One target is one small file
// (glsl_target.cpp, spirv_target.cpp; the SPIRV-Cross ones glsl330_target.cpp, essl300_target.cpp,
// hlsl_target.cpp, msl_target.cpp over cross_compile.h) and one line in targets.cpp.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stylc/artifacts.h"
#include "stylc/target_options.h"
#include "stylc/resources.h"

namespace stylc {

// A binding's slot on a target, as the manifest's keys and numbers (Vulkan: set and binding).
using BindingSlot = std::vector<std::pair<std::string, int>>;

class Backend {
 public:
  virtual ~Backend() = default;
  // The --target value, also the manifest's "language".
  virtual std::string_view name() const = 0;
  // The usual extension of the target's shader files (".glsl", ".spv").
  virtual std::string_view extension() const = 0;
  // The file written for `pass`, from its checked GLSL and SPIR-V. False, with `error` set, when
  // the target cannot express the pass (an internal error: every target takes every pass).
  virtual bool emit(const PassArtifact& pass, const TargetOptions& options, std::string& file, std::string& error) const = 0;
  // Where an engine binds `b` on this target.
  virtual BindingSlot slot(const Binding& b) const = 0;
  // The fragment shader's entry point in the file written (Metal reserves "main").
  virtual std::string_view entry_point() const { return "main"; }
  // The compile profile an engine passes to the target's compiler ("ps_6_0"), or "" where the
  // language has none.
  virtual std::string profile(const TargetOptions&) const { return ""; }
  // How a forward mesh pass's varying at `location` is matched on this target, beyond its name
  // and location (HLSL: {"semantic", "TEXCOORD0"}); empty where name or location is enough.
  virtual std::vector<std::pair<std::string, std::string>> varying_slot(int /*location*/) const { return {}; }
  // True for a target that takes only a forward material with no prepass (Godot 3: one shader per
  // material, no G-buffer of ours); the driver then compiles --mode forward --no-prepass.
  virtual bool material_only() const { return false; }
};

// nullptr for an unknown name.
const Backend* find_backend(std::string_view name);
// Every target, in the order --help lists them.
const std::vector<const Backend*>& backends();

}  // namespace stylc
