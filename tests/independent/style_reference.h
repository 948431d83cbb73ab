#pragma once
// A style evaluated from its file as written, from docs/style-format.md alone: the behavior
// expressions parsed here (their grammar), the base parametrizations and operators by their
// formulas in double precision, the maps from exact_maps.h, the layers composited by the
// documented W3C source-over. It never sees the compiler's reader, IR, transforms, baker or
// shaders, so a compiler that drops a visible layer, swaps operands or lights, folds a constant
// wrongly or loses a blend mode disagrees with it.
//
// Covered: diffuse, specular, silhouette, curvature (its cross stencil, gbuffer_reference.h),
// thickness, multiply (and *), screen, invert, map, value and colour maps, opacity, enabled,
// every blend mode. Not yet: noise (offset, texture, perturb), LIC, and curvature's other
// estimators and stencils: a style using one is reported as not covered.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "exact_maps.h"

namespace independent {

using Vec3 = std::array<double, 3>;

// What a pixel's parametrizations read: its view-space normal and position, curvature's kappa
// and the front and back depths.
struct Surface {
  Vec3 n, p;
  double kappa = 0, depth = 0, back_depth = 0;
};

struct Expr {
  std::string name;  // a call, a base parametrization, or "" for a number
  double number = 0;
  std::vector<Expr> args;
};

class StyleReference {
 public:
  // The style at `path`, with world-to-view rotation `view` (row-major 3x3 of the view matrix).
  // nullopt with `why` set when the style uses what the reference does not cover yet.
  static std::optional<StyleReference> load(const std::filesystem::path& path, const std::array<double, 9>& view,
                                            std::string& why);
  // Straight RGBA at a covered pixel (perspective view).
  Value shade(const Surface& s) const;
  // quality.curvature_width: the stencil's reach in pixels.
  int curvature_width() const { return curvature_width_; }

 private:
  struct Map {
    std::vector<Value> texels;
    bool constant = false;
  };
  struct Layer {
    Expr behavior;
    std::string value_map, color_map, blend = "normal";
    double opacity = 1;
  };
  double eval(const Expr& e, const Surface& s, const Vec3& n, const Vec3& v) const;
  std::map<std::string, Vec3> lights_;  // view space, unit
  std::map<std::string, Map> maps_;
  std::vector<Layer> layers_;
  double curvature_scale_ = 1, thickness_range_ = 1;
  int curvature_width_ = 1;
};

// The behavior grammar of docs/style-format.md; nullopt with `error` set on a syntax error.
std::optional<Expr> parse_behavior(const std::string& text, std::string& error);

}  // namespace independent
