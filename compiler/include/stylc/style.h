#pragma once
// The resolved style (stage 2's output): a style with every name resolved, every value type- and range-checked, every
// default filled in. Nothing after the resolver reports a user error about the style's text
// (only images that cannot be read, found while baking, and limits of the target).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "stylc/ops.h"
#include "stylc/params.h"
#include "stylc/span.h"

namespace stylc {

using Color = std::array<double, 4>;  // RGBA in [0, 1]; value maps use [0] only

struct Light {
  std::string name;
  Span span;
  std::array<double, 3> direction{0, 0, 1};  // world space, unit, toward the light
  double intensity = 1;
};

enum class MapKind { Value, Color };
enum class Interpolation { Linear, Smooth, Constant };

struct MapStop {
  double position = 0;
  Color value{0, 0, 0, 1};
  Span span;
};

struct PaintOp {
  enum class Tool { Flat, Gradient, Blur };
  Tool tool = Tool::Flat;
  double from_param = 0, to_param = 1;  // range: [a, b]
  Color value{0, 0, 0, 1};               // flat
  Color from{0, 0, 0, 1}, to{0, 0, 0, 1};  // gradient
  double sigma = 0;                      // blur, in parameter units
  Span span;
};

struct Map {
  std::string name;
  Span span;
  MapKind kind = MapKind::Value;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<MapStop> stops;  // empty when `image` is used
  std::string image;           // path as written
  std::string image_path;      // resolved against the style file's folder
  Span image_span;
  int row = 0;
  std::vector<PaintOp> paint;
  int resolution = 256;
  bool resolution_set = false;  // false: quality.map_resolution (or the image width) applies
  bool broken = false;          // had errors: kept so uses of its name report nothing more
};

struct Lic {
  enum class Field { Gradient, Tangent };
  Field field = Field::Gradient;
  int rotate = 0;
  double length = 8;
  int steps = 8;
  Span span;
};

struct Noise {
  enum class Type { Gradient, Cellular };
  std::string name;
  Span span;
  Type type = Type::Gradient;
  double frequency = 1;
  int octaves = 1;
  double lacunarity = 2;
  double gain = 0.5;
  double amplitude = 1;
  double regularity = 0.5;
  int seed = 0;
  // Where the noise is evaluated. Object: the model-space position relative to the object's
  // bounding sphere, (p - centre) / radius, so frequency counts features across the object and a
  // style transfers between meshes of any size (the engine passes the sphere as the "object"
  // uniform). Model: raw model units. Screen: at the object-space position, with octaves picked by
  // the pixel's view depth so the noise keeps its size on screen under zoom (docs/noise.md).
  enum class Space { Object, Model, Screen } space = Space::Object;
  std::optional<Lic> lic;
};

struct Quality {
  int map_resolution = 256;
  enum class AtlasFormat { Unorm8, Unorm16, Float32 } atlas_format = AtlasFormat::Unorm8;
  // Exact: within float32 rounding on every driver; Approx: degree acos_degree; Builtin: GLSL acos.
  enum class Acos { Exact, Approx, Builtin } acos = Acos::Exact;
  int acos_degree = 3;
  enum class Precision { High, Medium } precision = Precision::High;
  int noise_octaves_max = 8;
  double lic_steps_scale = 1.0;
  // Half: the LIC directions come from a field pass at half resolution in each axis.
  enum class LicField { Full, Half } lic_field = LicField::Full;
  // Half: each LIC pass filters at the even pixels only, a quarter of them, and the style pass
  // takes an edge-aware upsample (stylc::lic_upsample): no sample from across a depth jump.
  enum class LicResolution { Full, Half } lic_resolution = LicResolution::Full;
  // Auto: nearest for stepped maps, linear otherwise.
  enum class MapFilter { Auto, Nearest, Linear } map_filter = MapFilter::Auto;
  // Exact: 0.5 (1 + tanh y) as a logistic; Rational: a Pade form of tanh, clamped.
  enum class CurvatureMapping { Exact, Rational } curvature_mapping = CurvatureMapping::Exact;
  enum class CurvatureStencil { Cross, Box } curvature_stencil = CurvatureStencil::Cross;
  int curvature_width = 1;  // pixels between the centre and the differenced neighbours
  // Stencil: differences of neighbouring G-buffer normals (a normal+depth prepass in forward
  // mode). Derivatives: the approximation by the normal's screen-space derivatives within a 2x2
  // pixel quad, which needs no neighbour image (docs/accuracy-vs-time.md measures it). Mesh: the
  // mesh's per-vertex mean curvature (a G-buffer channel, or a vertex attribute in forward
  // mode), scaled to the image: it does not show the tessellation.
  enum class CurvatureEstimator { Stencil, Derivatives, Mesh } curvature_estimator = CurvatureEstimator::Stencil;
  // Drop: skip the noise octaves finer than the pixel footprint.
  enum class NoiseSubpixel { Keep, Drop } noise_subpixel = NoiseSubpixel::Keep;
  // The distance passes (passes/distance_passes.h): how far they look for a contour, in pixels at
  // 1080 lines (0: the style's widest width, 540 with sculpt); one more step-1 pass after or
  // before the jump flood; the floods at half resolution.
  double distance_max = 0;
  enum class DistancePasses { Jfa, JfaPlus1, OnePlusJfa } distance_passes = DistancePasses::Jfa;
  enum class DistanceResolution { Full, Half } distance_resolution = DistanceResolution::Full;
  // shadow(L) (passes/shadow_passes.h): the shadow map's texels per side; the depth bias in
  // texels (plus the filter's slope term); the percentage-closer filter's taps.
  int shadow_resolution = 2048;
  double shadow_bias = 1.0;
  enum class ShadowFilter { None, Pcf3, Pcf5 } shadow_filter = ShadowFilter::Pcf3;
  // The surface the normal-reading parametrizations see: the mesh's normals smoothed at this
  // scale, in bounding radii, where the mesh is loaded (0: the mesh's own). Only the manifest
  // carries it (its "surface_scale"): the generated code does not change.
  double surface_scale = 0;
};

// A resolved behavior expression (still a tree; lowering makes it a DAG).
struct Behavior {
  enum class Op { Constant, Parametrization, Multiply, Screen, Invert, Map, Offset, Texture };
  Op op = Op::Constant;
  // Parametrization: which base parametrization (a row of the op table with `parametrization`).
  ir::Op parametrization = ir::Op::Const;
  Span span;
  double value = 0;  // Constant; Offset: scale
  int ref = -1;      // Parametrization: its light if it takes one; Map: map; Offset/Texture: noise
  std::vector<Behavior> args;
};

enum class BlendMode { Normal, Multiply, Screen, Overlay, Add };

struct Layer {
  std::string name;
  Span span;           // the layer's list item
  Behavior behavior;
  int color_map = -1;  // -1: grey (v, v, v, 1)
  BlendMode blend = BlendMode::Normal;
  double opacity = 1;
  bool enabled = true;
  double extend = 0;  // pixels at 1080 lines drawn beyond the silhouette; 0: none
  Span extend_span;
};

// One row of stylc/params.h as the style sets it (the table's default and no span when unset).
struct Param {
  double value = 1;
  Span span;
};

inline std::vector<Param> default_params() {
  std::vector<Param> p;
  for (const ParamInfo& info : kParamTable) p.push_back(Param{info.default_value, {}});
  return p;
}

struct Style {
  std::string name;
  std::string description;
  std::vector<Light> lights;
  std::vector<Param> params = default_params();  // by kParamTable index
  std::vector<Map> maps;
  std::vector<Noise> noises;
  Quality quality;
  std::vector<Layer> layers;
};

// One `--quality KEY=VALUE` setting applied over `quality`, checked by the quality section's own
// rules. False, with a one-line message in `error`, for an unknown key or a bad value.
bool apply_quality_setting(const std::string& setting, Quality& quality, std::string& error);
// The knobs of `quality` that differ from the defaults, as KEY=VALUE settings
// apply_quality_setting() reads back.
std::vector<std::string> quality_settings(const Quality& quality);

const char* blend_name(BlendMode m);

}  // namespace stylc
