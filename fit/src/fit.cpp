#include "stylfit/fit.h"

#include <algorithm>
#include <cmath>

#include "stylfit/residuals.h"

namespace stylfit {

FitResult fit_style(const Scene& scene, const std::vector<Sample>& samples, const FitOptions& o) {
  check_samples(samples);
  FitResult result;
  for (const auto& l : samples[0].view.lights) result.lights.push_back(l.name);
  result.candidates = make_candidates(result.lights, scene.bounds().radius, o.products);
  const bool spatial = samples.size() == 1;
  result.spatial_folds = spatial;
  result.folds = spatial ? 4 : static_cast<int>(samples.size());

  // Painted pixels on the mesh, per sample.
  std::vector<SampleGBuffer> gbuffers;
  std::vector<std::vector<uint32_t>> painted(samples.size());
  size_t total = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    gbuffers.push_back(scene.gbuffer(s.view, s.painting.width, s.painting.height));
    const stylrun::GBufferImages& g = gbuffers.back();
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (g.covered(x, y) && s.painting.at(x, y, 3) > 0.5f) painted[i].push_back(static_cast<uint32_t>(g.pixel(x, y)));
    if (painted[i].empty())
      throw InputError(s.painting_file + ": error: no painted pixel lies on the mesh in this view (" + s.view.file + ")");
    total += painted[i].size();
  }
  // Beyond max_pixels, every k-th pixel: the fit's cost is linear in pixels, its accuracy is not.
  const size_t stride = std::max<size_t>(1, (total + o.max_pixels - 1) / o.max_pixels);
  Observations obs;
  obs.folds = result.folds;
  obs.values.resize(result.candidates.list.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    std::vector<uint32_t> used;
    for (size_t k = 0; k < painted[i].size(); k += stride) used.push_back(painted[i][k]);
    if (o.select.progress) o.select.progress("candidates evaluated on the samples", i + 1, samples.size());
    const auto values = evaluate_candidates(result.candidates, samples[i].view, gbuffers[i], used);
    const uint32_t w = samples[i].painting.width;
    for (uint32_t p : used) {
      const uint32_t x = p % w, y = p / w;
      const int bx = static_cast<int>(x) / o.block, by = static_cast<int>(y) / o.block;
      const int block = (bx % 2) + 2 * (by % 2);
      obs.block.push_back(static_cast<uint8_t>(block));
      obs.fold.push_back(static_cast<uint8_t>(spatial ? block : static_cast<int>(i)));
      obs.sample.push_back(static_cast<uint32_t>(i));
      obs.pixel.push_back(p);
      for (int c = 0; c < 3; ++c) obs.paint.push_back(samples[i].painting.at(x, y, c));
    }
    for (size_t c = 0; c < values.size(); ++c) obs.values[c].insert(obs.values[c].end(), values[c].begin(), values[c].end());
  }
  result.observed = obs.size();
  obs.usable.assign(obs.values.size(), 1);
  for (size_t c = 0; c < obs.values.size(); ++c)
    for (float v : obs.values[c])
      if (!std::isfinite(v)) {
        obs.usable[c] = 0;
        break;
      }
  result.selection = select_layers(result.candidates, obs, o.select);
  // Trimmed least squares: paint the stack misses by far more than the noise (a cast shadow, a
  // painted detail) would pull every map toward it and can win a wrong behavior the choice;
  // such pixels are left out and the stack chosen again, twice at most. They are what the
  // flags report.
  for (int round = 0; round < 2; ++round) {
    const std::vector<float> predicted = composite(result.selection.layers, obs);
    std::vector<float> abs_err(predicted.size());
    for (size_t i = 0; i < predicted.size(); ++i) abs_err[i] = std::abs(predicted[i] - obs.paint[i]);
    std::vector<float> sorted = abs_err;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    // The first round only takes gross misses: a fit pulled by a large region has large errors
    // everywhere, and its noise estimate with them. The second, on the cleaner fit, goes down to
    // four sigma of the noise.
    const double threshold = round == 0 ? 0.25 : std::max(0.1, 4 * 1.4826 * sorted[sorted.size() / 2]);
    std::vector<size_t> keep;
    for (size_t k = 0; k < obs.size(); ++k) {
      const float e = std::max({abs_err[k * 3], abs_err[k * 3 + 1], abs_err[k * 3 + 2]});
      if (e <= threshold) keep.push_back(k);
    }
    if (obs.size() - keep.size() < std::max<size_t>(20, obs.size() / 200)) break;
    result.trimmed = obs.size() - keep.size();
    const Observations kept = subset(obs, keep);
    SelectOptions again = o.select;
    if (o.select.progress)
      again.progress = [&](const std::string& stage, size_t done, size_t total) {
        o.select.progress("without " + std::to_string(result.trimmed) + " outliers, " + stage, done, total);
      };
    result.selection = select_layers(result.candidates, kept, again);
  }

  if (result.selection.layers.empty())
    throw InputError(samples[0].painting_file + ": error: no candidate behavior reproduces the paint (every one is undefined somewhere on it)");
  // The stack on every painted pixel (not only the strided ones), for the flags and the report.
  CandidateSet chosen;
  chosen.param_values = result.candidates.param_values;
  std::vector<FittedLayer> layers = result.selection.layers;
  for (size_t j = 0; j < layers.size(); ++j) {
    chosen.list.push_back(result.candidates.list[layers[j].candidate]);
    layers[j].candidate = j;
  }
  result.painted_range.assign(layers.size(), {1.0, 0.0});
  for (size_t i = 0; i < samples.size(); ++i) {
    Observations all;
    all.values = evaluate_candidates(chosen, samples[i].view, gbuffers[i], painted[i]);
    for (size_t j = 0; j < layers.size(); ++j)
      for (float v : all.values[j]) {
        result.painted_range[j].first = std::min<double>(result.painted_range[j].first, v);
        result.painted_range[j].second = std::max<double>(result.painted_range[j].second, v);
      }
    all.fold.assign(painted[i].size(), 0);
    const std::vector<float> predicted = composite(layers, all);
    SampleFit sf;
    sf.painted = painted[i].size();
    const Sample& s = samples[i];
    sf.fitted = stylrun::FloatImage(s.painting.width, s.painting.height, 4, 0.0f);
    double sse = 0;
    for (size_t k = 0; k < painted[i].size(); ++k) {
      const uint32_t x = painted[i][k] % s.painting.width, y = painted[i][k] / s.painting.width;
      for (int c = 0; c < 3; ++c) {
        sf.fitted.at(x, y, c) = predicted[k * 3 + c];
        const double e = predicted[k * 3 + c] - s.painting.at(x, y, c);
        sse += e * e;
      }
      sf.fitted.at(x, y, 3) = 1;
    }
    sf.rmse = std::sqrt(sse / (3.0 * static_cast<double>(sf.painted)));
    sf.psnr = sf.rmse > 0 ? -20 * std::log10(sf.rmse) : 99;
    result.samples.push_back(std::move(sf));
  }
  find_flags(samples, result);
  return result;
}

}  // namespace stylfit
