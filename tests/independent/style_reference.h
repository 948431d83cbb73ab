#pragma once
// A style evaluated from its file as written, from docs/style-format.md alone: the behavior
// expressions parsed here (their grammar), the base parametrizations and operators by their
// formulas in double precision, the maps from exact_maps.h, the layers composited by the
// documented W3C source-over. It never sees the compiler's reader, IR, transforms, baker or
// shaders, so a compiler that drops a visible layer, swaps operands or lights, folds a constant
// wrongly or loses a blend mode disagrees with it.
//
// Covered: diffuse, specular, silhouette, curvature (its cross stencil, gbuffer_reference.h),
// thickness, multiply (and *), screen, invert, map, solid noise (offset, texture, perturb;
// noise_reference.h) and its line integral convolution (lic_reference.h), contour, outside and
// sculpt with a layer's extend beyond the silhouette (exact distances, distance_reference.h: every
// quality.distance_passes is measured against them), shadow(L) by rays against the mesh's
// triangles (shadow_reference.h, given by set_scene), value and colour maps, opacity, enabled,
// every blend mode. Not covered: curvature's other estimators and stencils,
// quality.noise_subpixel: drop, quality.lic_field: half, quality.lic_resolution: half and, in a
// style that reads the distances, quality.distance_resolution: half: a style using one is
// reported as not covered.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "distance_reference.h"
#include "exact_maps.h"
#include "gbuffer_reference.h"
#include "lic_reference.h"
#include "noise_reference.h"
#include "shadow_reference.h"

namespace independent {

// Where shadow(L)'s ray starts, in bounding-sphere radii from the surface: past the float
// rounding of the G-buffer's position on its own triangle.
inline constexpr double kShadowRayStart = 1e-4;

using Vec3 = std::array<double, 3>;

// What a pixel's parametrizations read: its view-space normal and position, curvature's kappa,
// the front and back depths and the model-space position (noise).
struct Surface {
  Vec3 n, p, model{0, 0, 0};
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
  // shadow(L) needs the mesh (set_scene): without `with_scene` a style reading it is not covered.
  static std::optional<StyleReference> load(const std::filesystem::path& path, const std::array<double, 9>& view,
                                            std::string& why, bool with_scene = false);
  // The triangles shadow(L)'s rays meet (kept by pointer).
  void set_scene(const RayScene* scene) { scene_ = scene; }
  // The frame to shade: the G-buffer stylrun drew (kept by pointer) and the object's bounding
  // sphere, which places object-space noise. `map_bias` is added to every map lookup's
  // parameter: at a hard step of a map, a parameter that float32 and double compute an ulp
  // apart takes either side's colour, and both are right; evaluating at +-1e-4 brackets that.
  void set_frame(const GBufferImages& g, const Vec3& centre, double radius, double map_bias = 0);
  // The camera's tan(fov_y / 2), for noise in space: screen (view.json's fov_y_degrees).
  void set_tan_half_fov(double t) { tan_half_fov_ = t; }
  // Straight RGBA at covered pixel (x, y) of the frame (perspective view); for a style that
  // draws_outside(), at any pixel: outside the object what its extending layers leave there.
  Value shade(int x, int y) const;
  // Beyond the silhouette, the contour pixels as near to (x, y) as its nearest (the exact
  // transform's first), each of which a flood may keep: shade(x, y, k) reads everything at the
  // k-th, so a check brackets what every such choice gives. One (the nearest) elsewhere.
  size_t nearest_contours(int x, int y) const;
  Value shade(int x, int y, size_t k) const;
  // Whether a layer has `extend`: then the uncovered pixels are part of the image too.
  bool draws_outside() const { return draws_outside_; }
  // The value of `params.<name>` as read (its documented default when unset); std::out_of_range
  // naming it for a param docs/style-format.md does not list.
  double param(const std::string& name) const;

 private:
  struct Map {
    std::vector<Value> texels;
    bool constant = false;
  };
  struct Layer {
    Expr behavior;  // with its perturbations folded in as offset() and texture()
    std::string value_map, color_map, blend = "normal";
    double opacity = 1;
    double extend = 0;  // 0: on the object only
  };
  struct Noise {
    NoiseDef def;
    std::optional<LicDef> lic;
  };
  struct Pixel {
    int x, y;
    Surface s;
    Vec3 n, v;  // unit normal and view vector
    double outside = 0;  // D(p, c(p)) / extend where an extending layer is drawn beyond the object
  };
  Pixel pixel(int x, int y) const;
  double eval(const Expr& e, const Pixel& p) const;
  // The documented source-over of layer `l`, read at `p`, onto `stack`.
  void composite(const Layer& l, const Pixel& p, Value& stack) const;
  // d_N at the pixel: the noise, or its convolution along the gradient of `guide` (the
  // expression it perturbs). Images are computed once per frame, when first needed.
  double noise_value(const std::string& name, const Expr& guide, const Pixel& p) const;
  const std::vector<double>& image_of(const Expr& e) const;
  std::map<std::string, Vec3> lights_;  // view space, unit
  std::map<std::string, Vec3> world_lights_;  // world (= model) space, unit: shadow(L)'s rays
  std::array<double, 9> view_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const RayScene* scene_ = nullptr;
  std::map<std::string, Map> maps_;
  std::map<std::string, Noise> noises_;
  std::vector<Layer> layers_;
  // docs/style-format.md's params with their defaults: load() throws on any other key.
  std::map<std::string, double> params_ = {{"curvature_scale", 1}, {"thickness_range", 1}, {"contour_width", 8}};
  int curvature_width_ = 1;
  bool uses_curvature_ = false;  // kappa is computed only for a style that reads it
  bool uses_distance_ = false, draws_outside_ = false;  // the distances only for a style that reads them
  // quality.distance_max or its default, pixels at 1080 lines
  double reach_ = 0;
  DistanceFrame distance_;
  const GBufferImages* frame_ = nullptr;
  Vec3 centre_{0, 0, 0};
  double radius_ = 1, map_bias_ = 0;
  double tan_half_fov_ = 0.2679491924311227;  // stylrun's default 30 degrees
  mutable std::map<std::string, std::vector<double>> noise_images_;
  mutable std::map<const Expr*, std::vector<double>> expr_images_;   // a LIC guide over the frame
  mutable std::map<std::pair<std::string, const Expr*>, std::vector<double>> lic_images_;  // NaN: not yet
};

// The behavior grammar of docs/style-format.md; nullopt with `error` set on a syntax error.
std::optional<Expr> parse_behavior(const std::string& text, std::string& error);

}  // namespace independent
