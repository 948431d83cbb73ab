#include "stylfit/candidates.h"

#include <map>
#include <stdexcept>
#include <sstream>
#include <string_view>

#include "reference_evaluator.h"
#include "stylfit/scene.h"

namespace stylfit {
namespace {

// The values tried for each row of stylc::kParamTable, in its order, and the base
// parametrization that reads it.
struct ParamCandidates {
  const char* param;
  const char* behavior;
  std::vector<double> values;
  bool in_object_radii;  // scene units: the values are fractions of the bounding radius
};
const ParamCandidates kParamCandidates[] = {
    // Curvature values that separate sharp features from the overall shape, to every convex form
    // near 1 (docs/style-format.md, "Scale of kappa").
    {"curvature_scale", "curvature", {0.05, 0.2, 1.0}, false},
    {"thickness_range", "thickness", {1.0, 2.0}, true},
    // Pixels at 1080 lines: a hairline, the paper's ink outline and a broad one.
    {"contour_width", "contour", {2.0, 6.0, 16.0}, false},
};
// A style has at most 64 layers.
constexpr size_t kBatch = 60;

struct Base {
  std::string expr;
  std::string type;  // candidates of one type (curvature at two scales) are not multiplied
  ParamChoice params = kNoParams;
};

const ParamCandidates& candidates_for(size_t param) {
  const char* name = stylc::kParamTable[param].name;
  for (const ParamCandidates& c : kParamCandidates)
    if (std::string_view(c.param) == name) return c;
  throw std::invalid_argument("stylfit has no candidate values for param '" + std::string(name) +
                              "' (fit/src/candidates.cpp, kParamCandidates)");
}

// A param's reader that ops_not_candidates() lists (not yet evaluable: see there) still has its
// values, so the set knows every row of the table, but no candidate reads it.
bool not_a_candidate(const char* behavior) {
  for (const NotACandidate& n : ops_not_candidates())
    if (std::string_view(n.op) == behavior) return true;
  return false;
}

}  // namespace

CandidateSet make_candidates(const std::vector<std::string>& lights, double object_radius, bool products) {
  CandidateSet set;
  std::vector<Base> bases;
  for (const auto& l : lights) {
    bases.push_back({"diffuse(" + l + ")", "diffuse " + l});
    bases.push_back({"specular(" + l + ")", "specular " + l});
  }
  bases.push_back({"silhouette", "silhouette"});
  bases.push_back({"sculpt", "sculpt"});
  for (size_t p = 0; p < stylc::kParamCount; ++p) {
    const ParamCandidates& c = candidates_for(p);
    for (size_t i = 0; i < c.values.size(); ++i) {
      set.param_values[p].push_back(c.values[i] * (c.in_object_radii ? object_radius : 1.0));
      if (not_a_candidate(c.behavior)) continue;
      Base b{c.behavior, c.behavior};
      b.params[p] = static_cast<int>(i);
      bases.push_back(b);
    }
  }
  for (const Base& b : bases) set.list.push_back({b.expr, b.params, 1});
  if (!products) return set;
  for (size_t i = 0; i < bases.size(); ++i)
    for (size_t j = i + 1; j < bases.size(); ++j) {
      const Base &a = bases[i], &b = bases[j];
      if (a.type == b.type) continue;
      ParamChoice params = a.params;
      for (size_t p = 0; p < params.size(); ++p)
        if (params[p] < 0) params[p] = b.params[p];
      for (int inv = 0; inv < 4; ++inv) {
        const std::string x = inv & 1 ? "invert(" + a.expr + ")" : a.expr;
        const std::string y = inv & 2 ? "invert(" + b.expr + ")" : b.expr;
        set.list.push_back({x + " * " + y, params, 2});
      }
    }
  return set;
}

std::vector<std::vector<float>> evaluate_candidates(const CandidateSet& set, const SampleView& view,
                                                    const stylrun::GBufferImages& g,
                                                    const std::vector<uint32_t>& pixels) {
  std::vector<std::vector<float>> values(set.list.size());
  // One uniform block per choice of param values: group the candidates by them.
  std::map<ParamChoice, std::vector<size_t>> groups;
  for (size_t c = 0; c < set.list.size(); ++c) groups[set.list[c].params].push_back(c);
  for (const auto& [key, members] : groups) {
    for (size_t start = 0; start < members.size(); start += kBatch) {
      const size_t end = std::min(members.size(), start + kBatch);
      std::ostringstream text;
      text << "stylc: 1\n";
      if (!view.lights.empty()) {
        text << "lights:\n";
        for (const auto& l : view.lights) text << "  " << l.name << ": { direction: [0, 0, 1] }\n";
      }
      text << "layers:\n";
      // Opacity below 1 keeps every layer alive: the compiler drops layers under an opaque one.
      for (size_t k = start; k < end; ++k) text << "  - { behavior: \"" << set.list[members[k]].behavior << "\", opacity: 0.5 }\n";
      const stylc::CompileResult compiled = compile_text(text.str(), "stylfit-candidates.yaml", true);
      if (compiled.module.layers.size() != end - start)
        throw std::runtime_error("internal error: the candidate style lost layers in the optimizer");
      stylrun::UniformValues u;
      for (const stylc::Light& l : compiled.style.lights) {
        glm::vec4 d(0, 0, 1, 1);
        for (const auto& s : view.lights)
          if (s.name == l.name) d = glm::vec4(s.view_direction, s.intensity);
        u.lights.push_back({d.x, d.y, d.z, d.w});
      }
      u.view = {view.view_uniform.x, view.view_uniform.y, view.view_uniform.z, view.view_uniform.w};
      u.object = {view.object_center.x, view.object_center.y, view.object_center.z, 1.0f / view.object_radius};
      for (size_t p = 0; p < key.size(); ++p)
        if (key[p] >= 0) u.params[p] = static_cast<float>(set.param_values[p][key[p]]);
      const stylrun::ReferenceImage ref = stylrun::evaluate_reference(compiled, g, u);
      for (size_t k = start; k < end; ++k) {
        const std::vector<double>& b = ref.behaviors[k - start];
        std::vector<float>& out = values[members[k]];
        out.resize(pixels.size());
        for (size_t p = 0; p < pixels.size(); ++p) out[p] = static_cast<float>(b[pixels[p]]);
      }
    }
  }
  return values;
}

const std::vector<NotACandidate>& ops_not_candidates() {
  static const std::vector<NotACandidate> list = {
      {"const", "a constant layer is what any candidate's fitted value map can be: it adds nothing to choose from"},
      {"screen", "layers are merged by their blend modes (screen among them), which the fit chooses per layer"},
      {"map", "not a candidate: each layer's value and colour maps are solved for (map_smooth.cpp, map_banded.cpp)"},
      {"noise", "a painted example's texture is not a function of the G-buffer the fit could solve for"},
      {"offset", "it jitters with a noise, which the fit does not infer (see noise)"},
      {"lic", "it smears a noise, which the fit does not infer (see noise)"},
      {"outside", "0 on the object, the only pixels the fit reads (the painted, covered ones: fit.cpp), and allowed "
                  "only in a layer with extend, which the fit does not write"},
      {"shadow", "the fit evaluates candidates on the painted frame's G-buffer alone (fit.cpp), with no shadow map to "
                 "read: issue #28 item 4 makes shadow(L) a candidate"},
  };
  return list;
}

}  // namespace stylfit
