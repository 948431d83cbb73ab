#pragma once
// The layer stack stylfit builds: an opaque base, then layers over it, each with a candidate
// behavior, a blend mode and a fitted map. Over a known backdrop Cb every blend mode is linear in
// the layer's unknowns, so each layer's map is a least-squares fit (map_fit.h):
//
//   base      out = c                       u = c           (3 unknowns, channels apart)
//   normal    out = (1 - a) Cb + a c        u = (a, a c)    (4 unknowns)
//   screen    out = Cb + c (1 - Cb)         u = c           (alpha 1; black shows nothing)
//   multiply  out = Cb c = Cb - Cb (1 - c)  u = 1 - c       (alpha 1; white shows nothing)
//   add       out = min(1, Cb + c)          u = c           (alpha 1; black shows nothing)
//   overlay   out = 2 Cb c (Cb <= 0.5),     u = c           (alpha 1; grey 0.5 shows nothing)
//                   1 - 2 (1 - Cb)(1 - c)
//
// (add is fitted without its clamp, which only meets paint at white). Fixed, every layer is
// affine in its backdrop near the backdrop it has, out = A Cb + B per channel (add and overlay
// piecewise: linearized where the backdrop is), so the layers above one being refitted fold into
// its targets and rows.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "stylfit/candidates.h"
#include "stylfit/map_fit.h"

namespace stylfit {

enum class Blend { base, normal, screen, multiply, add, overlay };
// The blends a layer over the base is tried with.
inline constexpr Blend kOverBlends[] = {Blend::normal, Blend::screen, Blend::multiply, Blend::add, Blend::overlay};
const char* blend_name(Blend b);

struct FittedLayer {
  size_t candidate = 0;
  Blend blend = Blend::base;
  MapModel map;
  double cv_rmse = 0;  // held-out RMSE of the stack up to this layer, when it was added
};

// What the written colour map holds at t: straight RGB and alpha, clamped to [0, 1].
std::array<double, 4> layer_color(const FittedLayer& layer, double t);

// The painted pixels of every sample, with every candidate's value there.
struct Observations {
  int folds = 2;
  std::vector<float> paint;   // n * 3, straight RGB
  std::vector<uint8_t> fold;  // n: the held-out sample, or spatial block, of each pixel
  // n: the spatial block (kBlockFolds folds of 16-pixel blocks in a checkerboard) of each pixel:
  // the folds within a sample, for a model fitted on the samples but one.
  std::vector<uint8_t> block;
  std::vector<uint32_t> sample, pixel;       // n: where it came from (y * width + x)
  std::vector<std::vector<float>> values;    // [candidate][n]
  // A candidate with a NaN or infinite value anywhere (the reference gives them where a formula
  // breaks down) is never chosen: a style that makes them would show them.
  std::vector<uint8_t> usable;               // [candidate]
  size_t size() const { return fold.size(); }
};

inline constexpr int kBlockFolds = 4;

// The observations at the indices `idx` (in order).
Observations subset(const Observations& obs, const std::vector<size_t>& idx);

// The stack's colour at every observed pixel (layers[0] must be the base).
std::vector<float> composite(const std::vector<FittedLayer>& layers, const Observations& obs);

// out = A Cb + B, per channel, of a layer of colour `k` (layer_color) over the backdrop `cb` near it.
void blend_affine(Blend blend, const std::array<double, 4>& k, int c, double cb, double& A, double& B);

// The map data for a layer of `blend` over `below` (n * 3; unused for the base) under the
// affine effect A, B (n * 3 each; empty: identity) of the layers above it.
MapData layer_data(const Observations& obs, size_t candidate, Blend blend, const std::vector<float>& below,
                   const std::vector<float>& above_a, const std::vector<float>& above_b);

struct NearTie {
  size_t candidate;
  Blend blend;
  double cv_rmse;
};

struct SelectOptions {
  int max_layers = 4;
  int shortlist = 12;         // candidates fitted with cross-validation after screening
  double tie_ratio = 1.10;    // a near-tie: held-out RMSE within 10 % of the best
  double min_gain = 0.5;      // a layer is added when it halves the held-out and the training MSE,
  // or when it explains a region (select.cpp, explains_region): there it halves the held-out MSE
  // and the whole object's held-out and training MSE fall by region_gain.
  double region_gain = 0.9;
  double good_enough = 0.004; // RMSE below which no layer is added (about 48 dB)
  // Called as the work goes: the stage ("layer 2: screening") and how far it is (done of total).
  std::function<void(const std::string& stage, size_t done, size_t total)> progress;
};

struct Selection {
  std::vector<FittedLayer> layers;
  std::vector<std::vector<NearTie>> ties;  // per layer
  ParamChoice params = kNoParams;          // the param values the stack's candidates share
};

// Greedy: the best base, then the best layer over it while it pays, refitting the layers below
// each new one (backfitting) so the base is not left holding the highlight's average.
Selection select_layers(const CandidateSet& set, const Observations& obs, const SelectOptions& options = {});

}  // namespace stylfit
