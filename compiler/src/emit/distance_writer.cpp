#include "emit/distance_writer.h"

#include <set>

#include "emit/glsl_writer.h"
#include "mutants/mutants.h"

namespace stylc {

std::string write_distance_glsl(const DistanceInput& in) {
  const DistanceSettings& s = in.module.passes.distance.settings;
  const std::string stride = std::to_string(s.stride);
  const bool half = s.stride == 2;
  std::map<std::string, std::string> values{{"version", STYLC_VERSION},
                                            {"source", comment_text(in.source_name)},
                                            {"style", comment_text(in.module.name)},
                                            {"declarations", sampler_declarations(in.pass.resources)}};
  const std::string& kind = in.pass.kind;
  if (kind == "contour" || kind == "centre") {
    const bool centre = kind == "centre";
    values["what"] = centre ? "the centre-line pixels (sculpt) as the seeds of their jump flood"
                            : "the contour pixels as the seeds of their jump flood";
    values["test"] = centre ? "stylc_centre_pixel(p, size, stylc_contour_flood, " + stride + ")" : "stylc_contour_pixel(p, size)";
    // Half resolution: the block's four pixels as rows go down (lib/half_rows.glsl); the contour
    // test reads their window once (lib/contour_block.glsl).
    values["block_test"] =
        centre ? "for (int k = 0; k < 4; ++k) {\n    ivec2 p = base + ivec2(k % 2, (k / 2) * STYLC_ROWS_DOWN);\n"
                 "    seed[k] = all(greaterThanEqual(p, ivec2(0))) && all(lessThan(p, size)) && " + values["test"] + ";\n  }"
               : "stylc_contour_block(base, size, seed);";
    std::set<std::string> functions{centre ? "centre_seed" : "contour_seed"};
    if (half) functions.insert(centre ? "half_rows" : "contour_block");
    values["functions"] = in.templates.functions(functions);
    return render(in.templates.file(half ? "distance_seed_half.glsl" : "distance_seed.glsl"), values);
  }
  const int step = s.steps.at(static_cast<size_t>(in.pass.index));
  values["what"] = "jump pass " + std::to_string(in.pass.index + 1) + " of " + std::to_string(s.steps.size()) + " of the " +
                   (kind == "centre_jump" ? "centre-line" : "contour") + " flood";
  values["step"] = std::to_string(step);
  values["reach"] = glsl_float(s.reach);
  values["functions"] = in.templates.functions(half ? std::set<std::string>{"half_rows"} : std::set<std::string>{"screen_rows"});
  // A mutant that drops the diagonal candidates (tests/mutants): the flood then misses seeds.
  values["diagonals"] = mutant("emit-jump-axes-only") ? "dx != 0 && dy != 0" : "false";
  return render(in.templates.file(half ? "distance_jump_half.glsl" : "distance_jump.glsl"), values);
}

}  // namespace stylc
