#pragma once
// stylfit: a style inferred from painted examples (RR-9225 sec. 10.4). Renders each sample's
// G-buffer, evaluates the candidate behaviors there with the CPU reference, selects and fits the
// layers (layers.h), and checks what is left over: a painted region no candidate explains (a
// cast shadow, say) is flagged.
#include <string>
#include <vector>

#include "stylfit/layers.h"
#include "stylfit/sample.h"
#include "stylfit/scene.h"

namespace stylfit {

struct FitOptions {
  SelectOptions select;
  size_t max_pixels = 150000;  // painted pixels used, all samples together (a stride beyond)
  bool products = true;        // candidates include products of pairs
  int block = 16;              // one sample: spatial blocks of this many pixels form the folds
};

// A painted region the fitted style does not reproduce.
struct ResidualFlag {
  size_t sample = 0;
  uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixel box, inclusive
  size_t pixels = 0;
  double mean_error = 0;  // mean of the largest channel error over the region
};

struct SampleFit {
  size_t painted = 0;  // painted pixels on the mesh
  double rmse = 0;     // the fitted stack against the painting there
  double psnr = 0;
  stylrun::FloatImage fitted;  // the stack as the fitter predicts it (RGBA, alpha 0 unpainted)
};

struct FitResult {
  CandidateSet candidates;
  Selection selection;
  std::vector<std::string> lights;  // the samples' light names
  std::vector<SampleFit> samples;
  std::vector<ResidualFlag> flags;
  double noise = 0;      // robust estimate of the paint's noise (residual MAD, sigma units)
  double threshold = 0;  // error above which a pixel counts for a flag
  int folds = 0;
  bool spatial_folds = false;
  // Per layer: the range of its behavior's values over the painted pixels. A view that shows
  // values outside it gets colours nobody painted (the map's last painted value).
  std::vector<std::pair<double, double>> painted_range;
  size_t trimmed = 0;    // painted pixels left out of the final fit as outliers
  size_t observed = 0;   // painted pixels the fit used (all samples; a stride beyond max_pixels)
  std::string behavior(size_t layer) const { return candidates.list[selection.layers[layer].candidate].behavior; }
};

FitResult fit_style(const Scene& scene, const std::vector<Sample>& samples, const FitOptions& options = {});

// The style file (YAML): lights named and directed as in the first sample, one colour map per
// layer (banded: constant stops; smooth: linear stops), params for curvature and thickness.
std::string style_text(const FitResult& fit, const std::vector<Sample>& samples, const std::string& name);

// A file name as text: Linux names are bytes, but the report is Markdown (UTF-8) and the compiler
// puts a style's name into JSON, so each byte that is not well-formed UTF-8 becomes U+FFFD and a
// control character '?'.
std::string printable_path(const std::string& path);

// The report (Markdown): samples, layers with held-out errors, near-ties, flags.
std::string report_text(const FitResult& fit, const std::vector<Sample>& samples, const std::string& mesh,
                        const std::string& style_file);

}  // namespace stylfit
