#pragma once
// Checking one generated style end to end, shared by the gtest sample and the long-run CLI:
// compile() succeeds (it validates the SPIR-V of every pass), the style renders on lavapipe with
// zero validation-layer messages, every pixel is finite, and the image and every layer's
// behavior match the double-precision CPU reference (stylrun::validate: 2/255 with the step-bias
// rule). Also renders pairs of styles for the metamorphic checks.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "style_generator.h"
#include "stylc/compiler.h"
#include "stylrun/context.h"
#include "stylrun/float_image.h"
#include "stylrun/gpu_mesh.h"
#include "stylrun/mesh.h"
#include "stylrun/style_plan.h"
#include "stylrun/style_renderer.h"

namespace stylegen {

struct CheckSettings {
  uint32_t size = 40;               // square image, pixels
  double tolerance = 2.0 / 255.0;   // the accuracy bar of the runtime's validation
};

struct Render {
  stylc::CompileResult compiled;
  std::unique_ptr<stylrun::StylePlan> plan;
  std::unique_ptr<stylrun::StyleRenderer> renderer;
  stylrun::FrameUniforms frame;
  stylrun::FloatImage color;
};

struct CheckResult {
  bool ok = false;
  std::string stage;    // where it failed: "compile", "render", "validation layer", "non-finite", "reference"
  std::string message;  // what failed, with the report
  bool reference_checked = false;
  double max_error = 0;  // final image against the reference, when checked
  size_t passes = 0;     // render passes of the compiled style
};

class StyleChecker {
 public:
  // `ctx` must have validation enabled for the validation-layer check to mean anything.
  StyleChecker(stylrun::Context& ctx, CheckSettings settings = {});

  // Compiles and renders; on failure returns nullopt with `failure` filled.
  // `path` names the style in diagnostics.
  std::optional<Render> render(const std::string& yaml, const Scene& scene, CheckResult& failure,
                              const std::string& path = "generated.yaml");
  // The whole check of one style. `compare_reference` false skips only the reference comparison
  // (styles whose quality knobs trade accuracy by design, see reference_exact()).
  CheckResult check(const std::string& yaml, const Scene& scene, bool compare_reference,
                    const std::string& path = "generated.yaml");

  const CheckSettings& settings() const { return settings_; }

 private:
  struct LoadedMesh {
    stylrun::Mesh mesh;
    std::unique_ptr<stylrun::GpuMesh> gpu;
    stylrun::BoundingSphere bounds;
  };
  const LoadedMesh& mesh(const std::string& name);

  stylrun::Context& ctx_;
  CheckSettings settings_;
  std::map<std::string, LoadedMesh> meshes_;
};

// The text a failure prints so it can be reproduced: seed, scene, the YAML and the result.
std::string describe_failure(uint64_t seed, const Scene& scene, const std::string& yaml, const CheckResult& r);

// Pixels where an image of the style is not determined by the style alone: the reference
// evaluated with every map lookup moved by -bias and +bias differs there by more than
// `tolerance` (a hard step, or a map slope steep enough that float rounding moves the pixel).
// Metamorphic comparisons skip these pixels; everywhere else the rewrite must not move a pixel.
std::vector<bool> unstable_pixels(const Render& r, double tolerance);

}  // namespace stylegen
