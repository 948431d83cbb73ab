#pragma once
// The page's painting (docs/live.md, "Paint and fit"): strokes painted over the page's image of
// one view are a sample for stylfit (fit/, RR-9225 sec. 10.4), run as its own program on that
// view's view.json and the strokes as a PNG, as an artist would run it. The style it infers
// replaces STYLE.yaml, whose old text is kept as STYLE.yaml~; the loop then shows it like any save.
#include <string>

#include "stylrun/float_image.h"
#include "stylrun/style_renderer.h"
#include "style_file_edits.h"

namespace stylrun::live {

// `painting`: RGBA at the page's image size, row 0 at the top, alpha over 0.5 painted; `frame`:
// the uniforms of the view it was painted over. Answers {base, summary, report} when the fitted
// style was written, else {error}: 400 (stylfit's own message: nothing painted on the mesh, say),
// 409 (the file changed since the page read it) or 500.
EditAnswer fit_painting(const std::string& style_path, const std::string& base, const std::string& mesh,
                        const FrameUniforms& frame, const FloatImage& painting);

// GET /fit-progress: {running, stage} of the fit running now, from stylfit's --progress lines
// ("layer 2: screening candidates and blends (350), at 4.1 s": the stage, the candidates it
// tries, the time so far); {running: false, stage: ""} when none runs.
nlohmann::json fit_progress();

}  // namespace stylrun::live
