// The mutant table: every fault the hooks can switch on, with the stage it belongs to. Built only
// with -DSTYLC_MUTANTS=ON; stylc_mutants prints it for the runner (tests/mutants/run_mutants.py).
#include "mutants/mutants.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mutants/mutant_table.h"

namespace stylc {

const MutantInfo kMutants[] = {
    {"parser-drops-last-factor", "expr/expr_parser.cpp", "a * b * c parses as a * b: the last factor of a product of three or more is lost"},
    {"resolve-swaps-lights", "resolve/resolve_lights.cpp", "the first two lights exchange their directions"},
    {"resolve-flips-elevation", "resolve/resolve_lights.cpp", "elevation is measured below the XZ plane instead of above"},
    {"resolve-noise-drops-octave", "resolve/resolve_noise.cpp", "a gradient noise of several octaves loses its finest"},
    {"resolve-lic-steps-off-by-one", "resolve/resolve_noise.cpp", "a LIC takes one sample fewer each way than its `steps` (in the module: validation follows it)"},
    {"lower-drops-opacity", "lower/lower.cpp", "every layer is lowered at opacity 1"},
    {"lower-keeps-disabled", "lower/lower.cpp", "`enabled: false` layers are lowered as enabled"},
    {"lower-flips-curvature", "lower/lower.cpp", "the curvature_scale parameter is lowered with its sign flipped: convex reads as concave"},
    {"dce-drops-screen-layers", "transforms/eliminate_dead_code.cpp", "dead-code elimination counts every `blend: screen` layer as invisible"},
    {"dce-ignores-opacity", "transforms/eliminate_dead_code.cpp", "a normal-blend layer hides what lies below it whatever its opacity"},
    {"fold-screen-as-product", "transforms/fold_constants.cpp", "screen's constants merge as a product instead of through their complements"},
    {"fold-map-of-constant", "transforms/fold_constants.cpp", "map(constant, M) folds to the constant, as if M were the identity"},
    {"cse-ignores-reference", "transforms/eliminate_common_subexpressions.cpp", "value numbering ignores which light or map a node names: diffuse(key) = diffuse(fill)"},
    {"identity-map-ignores-values", "bake/map_baker.cpp", "any linear value map from 0 to 1 counts as the identity, whatever its values"},
    {"bake-shifts-texels", "bake/map_baker.cpp", "the baker evaluates texel i at the parameter of texel i - 1"},
    {"bake-ignores-constant", "bake/map_baker.cpp", "`interpolation: constant` is baked as linear"},
    {"emit-overlay-swaps-operands", "emit/glsl_writer.cpp", "overlay is written B(source, backdrop) instead of B(backdrop, source)"},
    {"emit-multiply-blend-as-normal", "emit/glsl_writer.cpp", "a `blend: multiply` layer is written as normal"},
    {"emit-noise-seed", "emit/glsl_writer.cpp", "the noise seed written into the shader is one more than the style's"},
    {"emit-lic-step-off-by-one", "emit/lic_writer.cpp", "a LIC pass takes one sample fewer each way than the style asks"},
    {"emit-jump-axes-only", "emit/distance_writer.cpp", "a jump pass of the distance floods skips its four diagonal candidates"},
};
const int kMutantCount = sizeof kMutants / sizeof kMutants[0];

bool mutant(const char* name) {
  static const char* chosen = [] {
    const char* env = std::getenv("STYLC_MUTANT");
    if (!env || !*env) return static_cast<const char*>(nullptr);
    for (const MutantInfo& m : kMutants)
      if (std::strcmp(m.name, env) == 0) return m.name;
    std::fprintf(stderr, "stylc: STYLC_MUTANT=%s names no mutant of this build (stylc_mutants lists them)\n", env);
    std::exit(3);
  }();
  return chosen && std::strcmp(chosen, name) == 0;
}

}  // namespace stylc
