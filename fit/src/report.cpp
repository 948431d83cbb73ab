// The report beside the style: what was fitted from what, how well it predicts held-out paint,
// which behaviors the samples cannot tell apart, and what no style can express.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "stylfit/fit.h"

namespace stylfit {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A file name as a Markdown code span inside a table row.
std::string code(const std::string& path) {
  std::string out = "`";
  for (char c : printable_path(path)) out += c == '`' ? std::string("'") : c == '|' ? std::string("\\|") : std::string(1, c);
  return out + "`";
}

std::string psnr(double rmse) { return rmse > 0 ? fmt("%.1f dB", -20 * std::log10(rmse)) : "exact"; }

}  // namespace

std::string printable_path(const std::string& path) {
  using nlohmann::json;
  // nlohmann's dump replaces what is not well-formed UTF-8 (overlong forms, surrogates, stray bytes).
  std::string text = json::parse(json(path).dump(-1, ' ', false, json::error_handler_t::replace)).get<std::string>();
  for (char& c : text)
    if ((c >= 0 && c < 0x20) || c == 0x7f) c = '?';
  return text;
}

std::string report_text(const FitResult& fit, const std::vector<Sample>& samples, const std::string& mesh,
                        const std::string& style_file) {
  std::ostringstream r;
  r << "# stylfit report\n\n";
  r << "Style written: " << code(style_file) << ", mesh " << code(mesh) << ".\n\n";
  r << "## Samples\n\n| # | view | painting | size | painted pixels on the mesh | fitted RMSE | PSNR |\n|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < samples.size(); ++i) {
    const SampleFit& s = fit.samples[i];
    r << "| " << i + 1 << " | " << code(samples[i].view.file) << " | " << code(samples[i].painting_file) << " | "
      << samples[i].painting.width << "x" << samples[i].painting.height << " | " << s.painted << " | "
      << fmt("%.4f", s.rmse) << " | " << psnr(s.rmse) << " |\n";
  }
  r << "\nModels are chosen by their error on held-out "
    << (fit.spatial_folds ? "spatial blocks (one sample: 4 folds of 16-pixel blocks)" : "samples (leave one sample out)")
    << ", never on random pixels.\n";
  if (samples.size() > 1) {
    bool moved = false;
    for (size_t i = 1; i < samples.size(); ++i)
      for (size_t k = 0; k < samples[i].view.lights.size(); ++k) {
        const glm::vec3 a = world_direction(samples[0].view, samples[0].view.lights[k].view_direction);
        const glm::vec3 b = world_direction(samples[i].view, samples[i].view.lights[k].view_direction);
        moved = moved || glm::dot(a, b) < 0.9999f;
      }
    if (moved)
      r << "The samples light the object from different directions: the style's lights are those of sample 1 "
           "(`stylrun --light NAME=AZ,EL` sets others).\n";
  }
  r << "\n## Layers\n\n| layer | behavior | blend | map | stops | painted range | held-out RMSE of the stack | PSNR |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (size_t j = 0; j < fit.selection.layers.size(); ++j) {
    const FittedLayer& l = fit.selection.layers[j];
    r << "| " << j + 1 << " | `" << fit.behavior(j) << "` | " << (j == 0 ? "base (opaque)" : blend_name(l.blend)) << " | "
      << (l.map.banded ? std::string("banded (constant stops)")
          : l.map.edge_width > 0 ? "banded with ramps " + fmt("%.4f", l.map.edge_width) + " wide (linear stops)"
                                 : "smooth (linear stops, penalty " + fmt("%g", l.map.lambda) + ")") << " | "
      << l.map.stops() << " | " << fmt("%.3f", fit.painted_range[j].first) << ".." << fmt("%.3f", fit.painted_range[j].second)
      << " | " << fmt("%.4f", l.cv_rmse) << " | " << psnr(l.cv_rmse) << " |\n";
  }
  r << "\nThe painted range is where the samples show each behavior: a view or light that shows values outside it "
       "gets the map's last painted colour there, which nobody painted.";
  for (size_t j = 0; j < fit.painted_range.size(); ++j)
    if (fit.painted_range[j].first > 0.1 || fit.painted_range[j].second < 0.9)
      r << " Layer " << j + 1 << "'s paint covers only " << fmt("%.2f", fit.painted_range[j].first) << " to "
        << fmt("%.2f", fit.painted_range[j].second) << " of `" << fit.behavior(j) << "`: paint a view (or light) that shows more of it.";
  r << "\n";
  const Selection& s = fit.selection;
  for (size_t p = 0; p < s.params.size(); ++p)
    if (s.params[p] >= 0)
      r << "\n`" << stylc::kParamTable[p].name << "`: " << fit.candidates.param_values[p][s.params[p]] << ".";
  r << "\n\n## Near-ties\n\n";
  bool any = false;
  for (size_t j = 0; j < s.ties.size(); ++j)
    for (const NearTie& t : s.ties[j]) {
      any = true;
      r << "- layer " << j + 1 << ": `" << fit.candidates.list[t.candidate].behavior << "` (" << blend_name(t.blend)
        << ") predicts held-out paint about as well, RMSE " << fmt("%.4f", t.cv_rmse) << " against "
        << fmt("%.4f", s.layers[j].cv_rmse) << ": these samples cannot tell them apart; paint one with another "
        << "light or view to decide.\n";
    }
  if (!any) r << "None: no other candidate comes within 10 % of the chosen layers' held-out error.\n";
  r << "\n## What no style expresses\n\n";
  if (fit.trimmed)
    r << fit.trimmed << " of the " << fit.observed << " painted pixels used were left out of the final fit: the "
      << "first fit missed them by far more than the paint's noise (trimmed least squares).\n\n";
  r << "Paint noise (robust estimate): " << fmt("%.4f", fit.noise) << "; a pixel counts as unexplained above "
    << fmt("%.3f", fit.threshold) << ".\n\n";
  if (fit.flags.empty()) {
    r << "No region: the style accounts for the paint everywhere (up to isolated pixels at band edges).\n";
  } else {
    for (const ResidualFlag& f : fit.flags)
      r << "- **flagged**: sample " << f.sample + 1 << " (" << code(samples[f.sample].painting_file) << "), " << f.pixels
        << " pixels in x " << f.x0 << ".." << f.x1 << ", y " << f.y0 << ".." << f.y1 << ", mean error "
        << fmt("%.3f", f.mean_error)
        << ": no layer stylfit fits reproduces it. It depends on more than the surface at the pixel and "
           "the lights (a cast shadow by another object, an occluder, a painted detail), or on a product of remapped "
           "behaviors that stylfit fits only as one behavior masked to where a light does not reach (a rim in the unlit "
           "part, and only when more than one sample shows it); the style leaves it out.\n";
  }
  return r.str();
}

}  // namespace stylfit
