#pragma once
// The grammar-based random style generator (issue #5, section 4): from a seed, a valid style
// using every feature of docs/style-format.md (lights in both forms, params, value and color
// maps with every interpolation and paint op, gradient/cellular noise with every key, LIC,
// every quality knob, layers with every blend mode and key, behaviors from the whole
// expression grammar), and the scene it is checked on. Deterministic: the same seed gives the
// same style on every machine (mt19937_64 is fully specified; no std::*_distribution, whose
// output the standard leaves to the library).
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "style_model.h"

namespace stylegen {

struct GeneratorOptions {
  int max_layers = 4;
  int max_depth = 3;          // behavior nesting below the layer's root
  double lic_chance = 0.04;   // a style with a smeared noise (LIC costs extra passes)
};

// Where the style is rendered: a built-in procedural mesh and an orbit.
struct Scene {
  std::string mesh;  // "builtin:sphere" ...
  float azimuth_deg = 30, elevation_deg = 20;
};

StyleModel generate(uint64_t seed, const GeneratorOptions& options = {});
Scene generate_scene(uint64_t seed);

// The compiler's operations (by their names in compiler/src/ops/op_table.cpp) that generate()
// never draws, each with the reason. The op checklist test (tests/ops) compiles generated styles
// and fails for an operation that is in neither their modules nor this list.
struct NotGenerated {
  const char* op;
  const char* reason;
};
const std::vector<NotGenerated>& ops_not_generated();

class Rng;

// One param the grammar writes: how often, and its value. The list is the generator's own (it
// shares no code with the compiler); stylegen.Generator.KnowsEveryParamOfTheTable compares it
// with stylc/params.h.
struct ParamGrammar {
  const char* name;
  double chance;
  double (*draw)(Rng& r);
  bool later = false;  // drawn from the later features' stream (style_generator.cpp, Generator)
};
std::span<const ParamGrammar> param_grammar();

// A small deterministic random source shared by the generator and the rewrites.
class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  double uniform();                        // [0, 1)
  double uniform(double lo, double hi);    // [lo, hi)
  double log_uniform(double lo, double hi);
  int integer(int lo, int hi);             // [lo, hi]
  bool chance(double p);
  double rounded(double lo, double hi, int decimals = 3);  // uniform, rounded (readable YAML)

 private:
  std::mt19937_64 engine_;
};

}  // namespace stylegen
