#pragma once
// Candidate behaviors: every base parametrization per light (diffuse, specular, shadow), each one that reads a param
// (stylc/params.h) at a few values of it, products of pairs with their inversions, and each
// behavior (or its inversion) masked to where a light does not reach (mask_maps()). They are evaluated by
// compiling them as the layers of small styles and running the CPU reference on a sample's
// G-buffer, so their formulas are the compiler's own.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gbuffer_images.h"
#include "stylc/params.h"
#include "stylfit/sample.h"
#include "stylfit/scene.h"

namespace stylfit {

// Per row of stylc::kParamTable: an index into CandidateSet::param_values[row], -1 for none.
using ParamChoice = std::array<int, stylc::kParamCount>;
inline constexpr ParamChoice kNoParams = [] {
  ParamChoice c{};
  c.fill(-1);
  return c;
}();

struct Candidate {
  std::string behavior;  // a behavior expression over the samples' light names
  ParamChoice params = kNoParams;  // the value of each param it reads; -1 for those it does not read
  int factors = 1;       // 1: a base parametrization, 2: a product, 3: one masked (the simpler wins a tie)
  std::vector<std::string> maps;  // the masks (mask_maps()) its behavior reads, by name
};

// A scalar map a candidate reads through map(...), written into the candidates' styles and the
// fitted one as `name: yaml`.
struct MaskMap {
  std::string name;
  std::string yaml;
};
// "unlitNN": 1 below diffuse NN/100 - 0.05, 0 above NN/100 + 0.05. A layer painted only where
// the surface is unlit (a rim in shadow: map(silhouette, rim) * map(diffuse(key), unlit)) is
// x * map(diffuse(L), unlitNN) with x the behavior or its inversion, whichever is 0 where the
// layer is off: its colour map then absorbs x's own remapping, and the mask does the rest.
const std::vector<MaskMap>& mask_maps();

struct CandidateSet {
  std::vector<Candidate> list;
  std::array<std::vector<double>, stylc::kParamCount> param_values;  // the values tried, per param
};

// `lights`: the samples' light names; `object_radius` scales the params in scene units.
// std::invalid_argument naming the param for a row of the param table stylfit has no values for.
CandidateSet make_candidates(const std::vector<std::string>& lights, double object_radius, bool products = true);

// The compiler's operations (by their names in compiler/src/ops/op_table.cpp) that no candidate
// uses, each with the reason. The op checklist test (tests/ops) compiles the candidates and fails
// for an operation that is in neither their modules nor this list.
struct NotACandidate {
  const char* op;
  const char* reason;
};
const std::vector<NotACandidate>& ops_not_candidates();

// The style whose layers are the candidates `which` (indices into set.list) over `lights`, each
// at opacity 0.5 so that the optimizer keeps it, with the masks they read: what
// evaluate_candidates compiles.
std::string candidates_style(const CandidateSet& set, const std::vector<size_t>& which, const std::vector<std::string>& lights);

// values[c][k]: candidate c at pixel pixels[k] (an index y * width + x) of the sample's G-buffer.
std::vector<std::vector<float>> evaluate_candidates(const CandidateSet& set, const SampleView& view,
                                                    const SampleGBuffer& g,
                                                    const std::vector<uint32_t>& pixels);

}  // namespace stylfit
