#pragma once
// Candidate behaviors: every base parametrization per light, curvature at a few scales,
// thickness at a few ranges, and products of pairs with their inversions. They are evaluated by
// compiling them as the layers of small styles and running the CPU reference on a sample's
// G-buffer, so their formulas are the compiler's own.
#include <cstdint>
#include <string>
#include <vector>

#include "gbuffer_images.h"
#include "stylfit/sample.h"

namespace stylfit {

struct Candidate {
  std::string behavior;  // a behavior expression over the samples' light names
  int curvature = -1;    // index into CandidateSet::curvature_scales; -1: reads no curvature
  int thickness = -1;    // index into CandidateSet::thickness_ranges; -1: reads no thickness
  int factors = 1;       // 1: a base parametrization, 2: a product (the simpler wins a tie)
};

struct CandidateSet {
  std::vector<Candidate> list;
  std::vector<double> curvature_scales;  // the style's params.curvature_scale
  std::vector<double> thickness_ranges;  // params.thickness_range, scene units
};

// `lights`: the samples' light names; `object_radius` sets the thickness ranges.
CandidateSet make_candidates(const std::vector<std::string>& lights, double object_radius, bool products = true);

// The compiler's operations (by their names in compiler/src/ops/op_table.cpp) that no candidate
// uses, each with the reason. The op checklist test (tests/ops) compiles the candidates and fails
// for an operation that is in neither their modules nor this list.
struct NotACandidate {
  const char* op;
  const char* reason;
};
const std::vector<NotACandidate>& ops_not_candidates();

// values[c][k]: candidate c at pixel pixels[k] (an index y * width + x) of the sample's G-buffer.
std::vector<std::vector<float>> evaluate_candidates(const CandidateSet& set, const SampleView& view,
                                                    const stylrun::GBufferImages& g,
                                                    const std::vector<uint32_t>& pixels);

}  // namespace stylfit
