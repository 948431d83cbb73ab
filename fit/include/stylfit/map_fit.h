#pragma once
// Fitting one layer's 1D map by regularized least squares on its behavior's values.
//
// The data of one map: for pixel k, the behavior's value t_k in [0, 1], the fold it belongs to
// (a held-out sample or spatial block), and per colour channel c a target y_kc and a design row
// r_kc of m numbers; the model is y_kc = r_kc . u(t_k), with u: [0, 1] -> R^m the map's unknowns
// (the straight colour of an opaque base, or alpha and alpha times colour of a layer over a known
// backdrop: every blend mode is linear in those, see layers.h).
//
// Two families: smooth maps, piecewise linear on K+1 uniform knots with a second-difference
// penalty whose weight is chosen by cross-validation over the folds; banded maps, piecewise
// constant with the optimal segmentation (dynamic programming over binned values) and the
// segment count chosen by cross-validation, breakpoints refined on fine bins.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace stylfit {

struct MapData {
  int m = 3;      // unknowns per map position
  int folds = 2;  // fold indices are 0..folds-1
  // Rows are r_kc = s e_c (each channel has its own unknown): the smooth fit then solves the
  // channels apart.
  bool diagonal = true;
  std::vector<float> t;       // n
  std::vector<uint8_t> fold;  // n
  std::vector<float> y;       // n * 3
  std::vector<float> r;       // n * 3 * m
  size_t size() const { return t.size(); }
  void reserve(size_t n) {
    t.reserve(n);
    fold.reserve(n);
    y.reserve(n * 3);
    r.reserve(n * 3 * m);
  }
};

struct MapModel {
  bool banded = false;
  int m = 3;
  std::vector<double> positions;  // smooth: the knots i / K; banded: each segment's start (the first 0)
  std::vector<double> values;     // positions.size() * m
  double lambda = 0;              // smooth: the penalty cross-validation chose
  // Banded maps whose edges are ramps (as a flat-painted map baked at 256 texels and read
  // linearly has): the ramps' width; the model is then piecewise linear (banded false) with two
  // stops per band.
  double edge_width = 0;
  std::vector<double> at(double t) const;
  int stops() const { return static_cast<int>(positions.size()); }
};

struct MapFit {
  MapModel model;
  double cv_sse = std::numeric_limits<double>::infinity();  // held out, every pixel counted once
  double train_sse = 0;                                     // the final model on all the data
  size_t samples = 0;                                       // pixel-channels (3 per pixel)
  double cv_mse() const { return samples ? cv_sse / static_cast<double>(samples) : cv_sse; }
};

struct MapFitOptions {
  int knots = 64;        // smooth maps: K (K+1 stops)
  int bins = 128;        // banded maps: bins of the segmentation
  int max_segments = 8;  // banded maps: at most this many bands
  bool smooth = true;
  bool banded = true;
};

MapFit fit_smooth(const MapData& data, int knots);
MapFit fit_banded(const MapData& data, int bins, int max_segments);
// Both families; the one with the lower held-out error (a banded map wins only when clearly
// better: it has the sharper edges a smooth map blurs, and misplaced ones when it is wrong).
MapFit fit_map(const MapData& data, const MapFitOptions& options = {});
// Held-out residuals y - r . u(t), n * 3: each fold's from the map fitted (fit_map) on the other
// folds, whose own cross-validation runs over `inner` (a fold label per pixel, inner_folds folds).
std::vector<float> held_out_residuals(const MapData& data, const std::vector<uint8_t>& inner, int inner_folds,
                                      const MapFitOptions& options = {});
// For screening many candidates: the training error of the best `segments`-band map on `bins`
// bins, without cross-validation.
double screen_error(const MapData& data, int bins, int segments);

}  // namespace stylfit
