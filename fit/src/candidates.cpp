#include "stylfit/candidates.h"

#include <cstdio>
#include <map>
#include <optional>
#include <set>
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
  for (size_t i = 0; i < lights.size(); ++i) {
    const std::string& l = lights[i];
    bases.push_back({"diffuse(" + l + ")", "diffuse " + l});
    bases.push_back({"specular(" + l + ")", "specular " + l});
    // Self-shadowing only: the maps are of the fitted mesh alone (a separate occluder's shadow
    // is not drawn by it and stays a flag).
    if (i < kMaxShadowLights) bases.push_back({"shadow(" + l + ")", "shadow " + l});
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
  // Masked to where a light does not reach (mask_maps()).
  for (const Base& b : bases)
    for (const auto& l : lights) {
      // Diffuse is the mask's own behavior; specular and shadow are 0 where it is 1 anyway.
      if (b.type == "diffuse " + l || b.type == "specular " + l || b.type == "shadow " + l) continue;
      for (const MaskMap& m : mask_maps())
        for (int inv = 0; inv < 2; ++inv)
          set.list.push_back({(inv ? "invert(" + b.expr + ")" : b.expr) + " * map(diffuse(" + l + "), " + m.name + ")",
                              b.params, 3, {m.name}});
    }
  return set;
}

const std::vector<MaskMap>& mask_maps() {
  static const std::vector<MaskMap> list = [] {
    std::vector<MaskMap> out;
    for (int edge : {35, 45, 55}) {
      char yaml[96];
      std::snprintf(yaml, sizeof yaml, "{ stops: [[0, 1], [%.2f, 1], [%.2f, 0], [1, 0]] }", edge / 100.0 - 0.05,
                    edge / 100.0 + 0.05);
      out.push_back({"unlit" + std::to_string(edge), yaml});
    }
    return out;
  }();
  return list;
}

std::string candidates_style(const CandidateSet& set, const std::vector<size_t>& which, const std::vector<std::string>& lights) {
  std::ostringstream text;
  text << "stylc: 1\n";
  if (!lights.empty()) {
    text << "lights:\n";
    for (const auto& l : lights) text << "  " << l << ": { direction: [0, 0, 1] }\n";
  }
  std::set<std::string> maps;
  for (size_t c : which) maps.insert(set.list[c].maps.begin(), set.list[c].maps.end());
  if (!maps.empty()) text << "maps:\n";
  for (const MaskMap& m : mask_maps())
    if (maps.count(m.name)) text << "  " << m.name << ": " << m.yaml << "\n";
  text << "layers:\n";
  // Opacity below 1 keeps every layer alive: the compiler drops layers under an opaque one.
  for (size_t c : which) text << "  - { behavior: \"" << set.list[c].behavior << "\", opacity: 0.5 }\n";
  return text.str();
}

std::vector<std::vector<float>> evaluate_candidates(const CandidateSet& set, const SampleView& view,
                                                    const SampleGBuffer& g,
                                                    const std::vector<uint32_t>& pixels) {
  std::vector<std::vector<float>> values(set.list.size());
  // One uniform block per choice of param values: group the candidates by them.
  std::map<ParamChoice, std::vector<size_t>> groups;
  for (size_t c = 0; c < set.list.size(); ++c) groups[set.list[c].params].push_back(c);
  for (const auto& [key, members] : groups) {
    for (size_t start = 0; start < members.size(); start += kBatch) {
      const size_t end = std::min(members.size(), start + kBatch);
      std::vector<size_t> which(members.begin() + static_cast<long>(start), members.begin() + static_cast<long>(end));
      std::vector<std::string> names;
      for (const auto& l : view.lights) names.push_back(l.name);
      const stylc::CompileResult compiled = compile_text(candidates_style(set, which, names), "stylfit-candidates.yaml", true);
      if (compiled.module.layers.size() != end - start)
        throw std::runtime_error("internal error: the candidate style lost layers in the optimizer");
      stylrun::UniformValues u;
      // The shadow maps and matrices index the view's lights, which the style declares in their
      // order; a copy of the G-buffer with the maps renumbered only if the compiler kept another.
      bool same_order = compiled.style.lights.size() == view.lights.size();
      for (size_t i = 0; i < compiled.style.lights.size(); ++i) {
        const stylc::Light& l = compiled.style.lights[i];
        glm::vec4 d(0, 0, 1, 1);
        std::array<float, 16> m{};
        for (size_t s = 0; s < view.lights.size(); ++s) {
          if (view.lights[s].name != l.name) continue;
          same_order = same_order && s == i;
          d = glm::vec4(view.lights[s].view_direction, view.lights[s].intensity);
          if (s < g.shadow_matrices.size()) m = g.shadow_matrices[s];
        }
        u.lights.push_back({d.x, d.y, d.z, d.w});
        u.shadow_matrices.push_back(m);
      }
      std::optional<stylrun::GBufferImages> renumbered;
      if (!same_order) {
        renumbered = static_cast<const stylrun::GBufferImages&>(g);
        for (stylrun::ShadowMapImage& map : renumbered->shadows) {
          const std::string& name = view.lights.at(static_cast<size_t>(map.light)).name;
          map.light = -1;
          for (size_t i = 0; i < compiled.style.lights.size(); ++i)
            if (compiled.style.lights[i].name == name) map.light = static_cast<int>(i);
        }
      }
      u.view = {view.view_uniform.x, view.view_uniform.y, view.view_uniform.z, view.view_uniform.w};
      u.object = {view.object_center.x, view.object_center.y, view.object_center.z, 1.0f / view.object_radius};
      for (size_t p = 0; p < key.size(); ++p)
        if (key[p] >= 0) u.params[p] = static_cast<float>(set.param_values[p][key[p]]);
      const stylrun::ReferenceImage ref = stylrun::evaluate_reference(
          compiled, renumbered ? *renumbered : static_cast<const stylrun::GBufferImages&>(g), u);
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
      {"noise", "a painted example's texture is not a function of the G-buffer the fit could solve for"},
      {"offset", "it jitters with a noise, which the fit does not infer (see noise)"},
      {"lic", "it smears a noise, which the fit does not infer (see noise)"},
      {"outside", "0 on the object, the only pixels the fit reads (the painted, covered ones: fit.cpp), and allowed "
                  "only in a layer with extend, which the fit does not write"},
  };
  return list;
}

}  // namespace stylfit
