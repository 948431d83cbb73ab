#pragma once
// The page's painting (docs/live.md, "Paint and fit"): strokes painted over the page's image of
// one view, fitted by stylfit (fit/, RR-9225 sec. 10.4) into a style that replaces STYLE.yaml,
// whose old text is kept as STYLE.yaml~; the loop then shows the fitted style like any save.
#include <memory>
#include <mutex>
#include <string>

#include "stylrun/style_renderer.h"
#include "style_file_edits.h"

namespace stylfit {
class Scene;
}

namespace stylrun::live {

class PageFit {
 public:
  explicit PageFit(std::string mesh);
  ~PageFit();

  // `rgba8`: the painting, width x height x 4 bytes, row 0 at the top, alpha > 127 painted;
  // `frame`: the uniforms of the view it was painted over. Answers {base, layers, report} when the
  // fitted style was written, else {error} with 400 (nothing painted on the mesh) or 409.
  EditAnswer fit(const std::string& style_path, const std::string& base, const FrameUniforms& frame,
                 const std::string& rgba8, uint32_t width, uint32_t height);

 private:
  std::string mesh_;
  std::mutex mutex_;                      // one fit at a time
  std::unique_ptr<stylfit::Scene> scene_;  // the mesh on its own Vulkan context, made by the first fit
};

}  // namespace stylrun::live
