#include "brute_force.h"

#include <stdexcept>

#include "stylc/spirv.h"

namespace bench {

namespace {

std::string brute_force_glsl(int radius) {
  return "#version 450\n"
         "// bench/distance: the nearest seed within " + std::to_string(radius) + " pixels, by trying them all.\n"
         "layout(set = 0, binding = 0) uniform sampler2D stylc_flood;\n"
         "layout(location = 0) out vec4 out_seed;\n"
         "void main() {\n"
         "  ivec2 t = ivec2(gl_FragCoord.xy);\n"
         "  ivec2 size = textureSize(stylc_flood, 0);\n"
         "  const int R = " + std::to_string(radius) + ";\n"
         "  vec4 best = vec4(0.0);\n"
         "  int best_d2 = 0x7fffffff;\n"
         "  for (int dy = -R; dy <= R; ++dy)\n"
         "    for (int dx = -R; dx <= R; ++dx) {\n"
         "      ivec2 q = t + ivec2(dx, dy);\n"
         "      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;\n"
         "      vec4 c = texelFetch(stylc_flood, q, 0);\n"
         "      int d2 = dx * dx + dy * dy;\n"
         "      if (c.z > 0.5 && d2 < best_d2) { best_d2 = d2; best = c; }\n"
         "    }\n"
         "  out_seed = best;\n"
         "}\n";
}

}  // namespace

stylrun::StylePlan with_brute_force(stylrun::StylePlan plan, const std::string& flood, int radius) {
  std::string log;
  const auto spirv = stylc::compile_glsl_fragment(brute_force_glsl(radius), log);
  if (!spirv) throw std::runtime_error("bench/distance: the brute-force shader does not compile: " + log);
  std::vector<stylrun::PassPlan> passes;
  std::string last;
  size_t at = 0;
  for (const stylrun::PassPlan& p : plan.passes) {
    if (p.role == flood + "_jump") {
      if (last.empty()) at = passes.size();
      last = p.name;
      continue;
    }
    passes.push_back(p);
  }
  if (last.empty()) throw std::runtime_error("bench/distance: the style has no " + flood + " flood");
  stylrun::PassPlan brute;
  brute.name = last;
  brute.role = flood + "_jump";
  brute.fragment_spirv = *spirv;
  brute.inputs = {{0u, "pass:" + flood}};
  brute.outputs = {{last, VK_FORMAT_R32G32B32A32_SFLOAT}};
  passes.insert(passes.begin() + static_cast<long>(at), std::move(brute));
  plan.passes = std::move(passes);
  return plan;
}

}  // namespace bench
