#pragma once
// A style as the generator builds it: a structured mirror of docs/style-format.md, kept apart
// from the compiler's own types on purpose (the generator must not share the code it tests).
// Metamorphic rewrites edit this model; to_yaml() writes it as a style file.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stylegen {

// A behavior expression (the grammar of docs/style-format.md, "Behavior expressions").
struct Expr {
  // The distance parametrizations come last: the generator draws the first six by index.
  enum class Kind {
    Constant, Diffuse, Specular, Silhouette, Curvature, Thickness, Multiply, Screen, Invert, Map, Offset, Texture,
    Contour, Outside, Sculpt
  };
  Kind kind = Kind::Constant;
  double value = 0;          // Constant: the number; Offset: the scale
  std::string constant_text;  // Constant/Offset scale: how the number is spelled ("+.5", "5e-1")
  std::string ref;            // light (may be empty: one-light shorthand), map or noise name
  bool bare = false;          // silhouette / diffuse / contour ... without parentheses
  bool infix = false;         // Multiply written a * b * c
  bool parenthesized = false; // wrapped in ( ... )
  std::vector<Expr> args;
};

struct Light {
  std::string name;
  bool angles = true;  // azimuth/elevation, else direction
  double azimuth = 0, elevation = 0;
  std::array<double, 3> direction{0, 0, 1};
  std::optional<double> intensity;
};

// A value map stop holds one number; a color stop four (r, g, b, a) and how it is spelled.
struct Value {
  bool color = false;
  std::array<double, 4> rgba{0, 0, 0, 1};
  enum class Spelling { Hex6, Hex8, List3, List4 } spelling = Spelling::List4;
};

struct Stop {
  double position = 0;
  Value value;
};

struct PaintOp {
  enum class Tool { Flat, Gradient, Blur } tool = Tool::Flat;
  double from_param = 0, to_param = 1;
  Value value, from, to;  // flat: value; gradient: from, to
  double sigma = 0.05;
};

struct MapDef {
  std::string name;
  bool color = false;
  std::vector<Stop> stops;
  std::optional<std::string> interpolation;  // "linear" | "smooth" | "constant"
  std::vector<PaintOp> paint;
  std::optional<int> resolution;
  bool flow = true;  // written as { ... } or as a block
};

struct Lic {
  std::optional<std::string> field;  // gradient | tangent
  std::optional<int> rotate;         // 0 | 90
  std::optional<double> length;
  std::optional<int> steps;
};

struct NoiseDef {
  std::string name;
  bool cellular = false;
  std::optional<double> frequency, lacunarity, gain, amplitude, regularity;
  std::optional<int> octaves;
  std::optional<int64_t> seed;
  std::optional<std::string> space;  // only "screen" is generated (object is the default)
  std::optional<Lic> lic;
};

struct Quality {
  std::optional<int> map_resolution;
  std::optional<std::string> atlas_format, acos, precision;
  std::optional<int> acos_degree, noise_octaves_max;
  std::optional<double> lic_steps_scale;
  std::optional<std::string> lic_field, noise_subpixel, map_filter, curvature_stencil;
  std::optional<int> curvature_width;
  std::optional<double> distance_max;
  std::optional<std::string> distance_passes, distance_resolution;
  std::optional<double> surface_scale;
};

struct Perturb {
  bool offset = true;  // offset: { noise, scale } or texture: { noise }
  std::string noise;
  double scale = 0;
};

struct Layer {
  std::optional<std::string> name;
  Expr behavior;
  std::vector<Perturb> perturb;
  std::optional<std::string> value_map, color_map, blend;
  std::optional<double> opacity;
  std::optional<bool> enabled;
  std::optional<double> extend;  // drawn beyond the silhouette: the only layers `outside` may be in
  bool flow = false;
};

struct StyleModel {
  std::optional<std::string> name, description;
  std::vector<Light> lights;
  std::vector<std::pair<std::string, double>> params;  // `params:`, in the order written
  std::vector<MapDef> maps;
  std::vector<NoiseDef> noises;
  std::optional<Quality> quality;
  std::vector<Layer> layers;

  const MapDef* find_map(const std::string& name) const;
  const NoiseDef* find_noise(const std::string& name) const;
};

// The style file text. Numbers are written so that they read back as the same double.
std::string to_yaml(const StyleModel& style);
// One behavior expression as it appears after `behavior:`.
std::string to_text(const Expr& e);

// Whether the CPU reference is expected to match the GPU within the accuracy bar: false for
// quality knobs that trade accuracy by design (acos: approx below degree 3; docs/style-format.md
// gives their error bounds, which value maps multiply by their slope).
bool reference_exact(const StyleModel& style);

// A distance parametrization (contour, outside, sculpt) or a layer drawn beyond the silhouette
// (extend): the styles with distance passes.
bool uses_distance(const StyleModel& style);

}  // namespace stylegen
