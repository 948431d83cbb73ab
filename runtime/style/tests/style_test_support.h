#pragma once
// Rendering a style in a test: compile (from a file or text), plan, G-buffer, style pass.
#include <memory>
#include <string>

#include "stylrun/style_renderer.h"
#include "stylrun/validation.h"
#include "test_support.h"

namespace stylrun::test {

struct Rendered {
  stylc::CompileResult compiled;
  std::unique_ptr<StylePlan> plan;
  std::unique_ptr<StyleRenderer> renderer;
  FrameUniforms frame;
  FloatImage color;
};

stylc::CompileResult compile_file(const std::string& path, stylc::ShadingMode mode = stylc::ShadingMode::Deferred);
stylc::CompileResult compile_text(const std::string& yaml);
// With quality overrides ("key=value", as stylc --quality).
stylc::CompileResult compile_file(const std::string& path, const std::vector<std::string>& quality);

// Renders `compiled` (moved in) on `mesh` at size x size.
Rendered render(stylc::CompileResult compiled, const std::string& mesh, uint32_t size, const ViewSettings& view = {},
                RowOrder rows = RowOrder::down, GBufferPrecision precision = GBufferPrecision::manifest);
// At width x height.
Rendered render(stylc::CompileResult compiled, const std::string& mesh, VkExtent2D size, const ViewSettings& view = {},
                RowOrder rows = RowOrder::down, GBufferPrecision precision = GBufferPrecision::manifest);

// stylrun run as a user runs it (STYLRUN_BINARY, `env` before it), stdout and stderr together.
struct Result {
  int status = -1;
  std::string out;
};
Result run(const std::string& args, const std::string& env = "");

// The style files of styles/, sorted.
std::vector<std::string> example_styles();

// A gtest parameter name for a style file: its stem with every non-alphanumeric as '_'.
std::string style_test_name(const testing::TestParamInfo<std::string>& info);

}  // namespace stylrun::test
