// The map fitters on synthetic data with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "stylfit/layers.h"
#include "stylfit/map_fit.h"

namespace stylfit {
namespace {

// n pixels with t spread over [0, 1], the folds in contiguous runs (as spatial blocks are).
MapData base_data(size_t n, const std::function<std::array<double, 3>(double)>& f, double noise, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, noise > 0 ? noise : 1);
  MapData d;
  d.m = 3;
  d.folds = 4;
  for (size_t k = 0; k < n; ++k) {
    const double t = u(rng);
    d.t.push_back(static_cast<float>(t));
    d.fold.push_back(static_cast<uint8_t>((k / 50) % 4));
    const auto c = f(t);
    for (int ch = 0; ch < 3; ++ch) {
      d.y.push_back(static_cast<float>(c[ch] + (noise > 0 ? g(rng) : 0)));
      for (int e = 0; e < 3; ++e) d.r.push_back(e == ch ? 1.0f : 0.0f);
    }
  }
  return d;
}

std::array<double, 3> bands(double t) {
  if (t < 0.3) return {0.1, 0.2, 0.3};
  if (t < 0.55) return {0.8, 0.4, 0.2};
  if (t < 0.8) return {0.5, 0.9, 0.1};
  return {1.0, 1.0, 0.9};
}

TEST(MapFit, BandedRecoversBreakpointsAndColours) {
  const MapData d = base_data(20000, bands, 0);
  const MapFit f = fit_map(d);
  ASSERT_TRUE(f.model.banded);
  ASSERT_EQ(f.model.stops(), 4);
  const double edges[] = {0, 0.3, 0.55, 0.8};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(f.model.positions[k], edges[k], 1e-3) << "band " << k;
    const auto want = bands(edges[k] + 0.01);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.model.values[k * 3 + c], want[c], 1e-5);
  }
  EXPECT_LT(f.cv_mse(), 1e-3);  // held out on bins: the bins on an edge hold both colours
}

TEST(MapFit, BandedWithNoiseKeepsTheBandCount) {
  const MapData d = base_data(20000, bands, 0.03, 7);
  const MapFit f = fit_banded(d, 128, 8);
  EXPECT_EQ(f.model.stops(), 4);  // more bands only fit noise, which held-out folds punish
  EXPECT_NEAR(f.model.positions[2], 0.55, 4e-3);
}

// No channel is linear in t: a line costs no penalty, and any weight fits it.
std::array<double, 3> ramp(double t) { return {0.5 + 0.4 * std::sin(6 * t), 0.5 + 0.4 * std::cos(5 * t), 0.2 + 0.7 * t * t * t}; }

TEST(MapFit, SmoothPenaltyChosenByCrossValidation) {
  // Clean data: the smallest penalties fit best; noisy data: cross-validation must smooth more.
  const MapFit clean = fit_smooth(base_data(5000, ramp, 0), 64);
  const MapFit noisy = fit_smooth(base_data(5000, ramp, 0.1, 3), 64);
  EXPECT_LT(clean.model.lambda, noisy.model.lambda);
  // The noisy fit lies far closer to the truth than the noise (0.1): the penalty averaged it out.
  double err = 0;
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const auto want = ramp(t);
    const auto got = noisy.model.at(t);
    for (int c = 0; c < 3; ++c) err = std::max(err, std::abs(got[c] - want[c]));
  }
  EXPECT_LT(err, 0.05);
  // A smooth truth is fitted by a smooth map, not by bands.
  EXPECT_FALSE(fit_map(base_data(5000, ramp, 0.01, 4)).model.banded);
}

TEST(MapFit, LayerOverKnownBackdropRecoversAlphaAndColour) {
  // A white highlight whose alpha ramps with t, normal-blended over a backdrop that varies
  // independently of t: the (alpha, alpha colour) fit must recover both.
  Observations obs;
  obs.folds = 2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<float> below;
  obs.values.resize(1);
  for (int k = 0; k < 8000; ++k) {
    const double t = u(rng), a = std::clamp((t - 0.6) / 0.3, 0.0, 1.0);
    obs.values[0].push_back(static_cast<float>(t));
    obs.fold.push_back(static_cast<uint8_t>((k / 100) % 2));
    obs.sample.push_back(0);
    obs.pixel.push_back(k);
    const double cb[3] = {u(rng) * 0.5, u(rng) * 0.5, 0.3};
    const double cs[3] = {1.0, 0.95, 0.8};
    for (int c = 0; c < 3; ++c) {
      below.push_back(static_cast<float>(cb[c]));
      obs.paint.push_back(static_cast<float>((1 - a) * cb[c] + a * cs[c]));
    }
  }
  const MapData d = layer_data(obs, 0, Blend::normal, below, {}, {});
  MapFitOptions o;
  o.banded = false;
  FittedLayer layer;
  layer.blend = Blend::normal;
  layer.map = fit_map(d, o).model;
  for (double t : {0.2, 0.75, 0.95}) {
    const auto col = layer_color(layer, t);
    EXPECT_NEAR(col[3], std::clamp((t - 0.6) / 0.3, 0.0, 1.0), 0.03) << t;
    if (t > 0.7) {
      EXPECT_NEAR(col[2], 0.8, 0.03) << t;
    }
  }
}

TEST(MapFit, ScreeningRanksTheTrueParameterFirst) {
  Observations obs;
  obs.folds = 2;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  obs.values.resize(2);
  for (int k = 0; k < 4000; ++k) {
    const double t = u(rng), other = 0.5 * t + 0.5 * u(rng);
    obs.values[0].push_back(static_cast<float>(other));
    obs.values[1].push_back(static_cast<float>(t));
    obs.fold.push_back(k % 2);
    const auto c = bands(t);
    for (int ch = 0; ch < 3; ++ch) obs.paint.push_back(static_cast<float>(c[ch]));
  }
  const double wrong = screen_error(layer_data(obs, 0, Blend::base, {}, {}, {}), 64, 8);
  const double right = screen_error(layer_data(obs, 1, Blend::base, {}, {}, {}), 64, 8);
  // 64 bins: the bins that hold a band edge mix two colours, so `right` is not zero.
  EXPECT_LT(right * 20, wrong);
}

// Paint rounded to 8 bits, drawn by a ramp over candidate 1 (a product) exactly and over
// candidate 0 (a base parametrization) within 0.001: the product's held-out error is 20 % lower,
// but both are at the rounding's floor, where it tells nothing: the simpler is chosen.
TEST(MapFit, AtThe8BitFloorTheSimplerCandidateWins) {
  CandidateSet set;
  set.list = {{"diffuse(key)", kNoParams, 1}, {"diffuse(key) * shadow(key)", kNoParams, 2}};
  Observations obs;
  obs.folds = 2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> jitter(0, 0.001);
  obs.values.resize(2);
  for (uint32_t k = 0; k < 6000; ++k) {
    const double t = u(rng);
    obs.values[0].push_back(static_cast<float>(std::clamp(t + jitter(rng), 0.0, 1.0)));
    obs.values[1].push_back(static_cast<float>(t));
    obs.fold.push_back(k % 2);
    obs.block.push_back(static_cast<uint8_t>(k % 4));
    obs.sample.push_back(k % 2);
    obs.pixel.push_back(k);
    for (double c : {0.2 + 0.6 * t, 0.7 - 0.5 * t, 0.1 + 0.3 * t}) obs.paint.push_back(static_cast<float>(std::round(c * 255) / 255));
  }
  obs.usable.assign(2, 1);
  const Selection s = select_layers(set, obs, {});
  ASSERT_FALSE(s.layers.empty());
  EXPECT_EQ(s.layers[0].candidate, 0u);
}

// add and overlay over a varying backdrop: the paint made by the format's own formulas
// (docs/style-format.md, Compositing, alpha 1) is reproduced by the fitted layer, through
// layer_data (the fit) and composite (what the style draws), which must agree.
TEST(MapFit, AddAndOverlayLayersOverABackdropAreRecovered) {
  for (Blend blend : {Blend::add, Blend::overlay}) {
    Observations obs;
    obs.folds = 2;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    obs.values.resize(2);  // 0: the backdrop's behavior, 1: the layer's
    for (int k = 0; k < 6000; ++k) {
      const double b = u(rng), t = u(rng);
      obs.values[0].push_back(static_cast<float>(b));
      obs.values[1].push_back(static_cast<float>(t));
      obs.fold.push_back(static_cast<uint8_t>((k / 100) % 2));
      // The layer's colour, two bands; add never reaches its clamp here (it is fitted without it).
      const double cs = t < 0.5 ? 0.1 : blend == Blend::add ? 0.3 : 0.7;
      for (int c = 0; c < 3; ++c) {
        const double cb = 0.2 + 0.5 * b;
        obs.paint.push_back(static_cast<float>(blend == Blend::add ? std::min(1.0, cb + cs)
                                               : cb <= 0.5         ? 2 * cb * cs
                                                                   : 1 - 2 * (1 - cb) * (1 - cs)));
      }
    }
    FittedLayer base;
    base.candidate = 0;
    base.blend = Blend::base;
    base.map.m = 3;
    base.map.positions = {0, 1};
    base.map.values = {0.2, 0.2, 0.2, 0.7, 0.7, 0.7};
    const std::vector<float> below = composite({base}, obs);
    FittedLayer layer;
    layer.candidate = 1;
    layer.blend = blend;
    layer.map = fit_map(layer_data(obs, 1, blend, below, {}, {})).model;
    EXPECT_NEAR(layer_color(layer, 0.25)[0], 0.1, 0.01) << blend_name(blend);
    EXPECT_NEAR(layer_color(layer, 0.75)[0], blend == Blend::add ? 0.3 : 0.7, 0.01) << blend_name(blend);
    const std::vector<float> got = composite({base, layer}, obs);
    double worst = 0;
    for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(double(got[i]) - obs.paint[i]));
    EXPECT_LT(worst, 0.02) << blend_name(blend);
  }
}

// Held-out residuals come from maps fitted without the pixel's fold: a band only one fold shows
// is not predicted for it, while the bands both show are.
TEST(MapFit, HeldOutResidualsPredictEachFoldFromTheOthers) {
  MapData d;
  d.m = 3;
  d.folds = 2;
  std::vector<uint8_t> inner;
  for (int k = 0; k < 4000; ++k) {
    const int fold = k % 2;
    // Fold 1 alone reaches t above 0.8, where the paint is white.
    const double t = fold == 0 ? 0.8 * k / 4000.0 : 1.0 * k / 4000.0;
    d.t.push_back(static_cast<float>(t));
    d.fold.push_back(static_cast<uint8_t>(fold));
    inner.push_back(static_cast<uint8_t>((k / 50) % 4));
    for (int c = 0; c < 3; ++c) {
      d.y.push_back(t > 0.8 ? 1.0f : t > 0.4 ? 0.5f : 0.2f);
      for (int e = 0; e < 3; ++e) d.r.push_back(e == c ? 1.0f : 0.0f);
    }
  }
  const std::vector<float> res = held_out_residuals(d, inner, 4);
  ASSERT_EQ(res.size(), d.size() * 3);
  double shared = 0, alone = 0;
  for (size_t k = 0; k < d.size(); ++k) {
    const double e = std::abs(res[k * 3]);
    if (d.t[k] > 0.85) alone = std::max(alone, e);
    else if (d.t[k] < 0.35 || (d.t[k] > 0.45 && d.t[k] < 0.75)) shared = std::max(shared, e);
  }
  EXPECT_LT(shared, 0.05);
  EXPECT_GT(alone, 0.4);  // predicted as the last band fold 0 shows (0.5), not the white
}

}  // namespace
}  // namespace stylfit
