// The hard-case G-buffer (runtime/reference/hard_gbuffer.h) on the GPU through every pass of a
// style that uses every node kind, noise and both LIC fields included: every node's value, every
// pass output and the image are finite, and the image and behaviors match the reference (whose
// own test proves it finite on the same input).
#include <cmath>

#include "gbuffer_fixture.h"
#include "hard_gbuffer.h"
#include "style_test_support.h"

namespace stylrun::test {
namespace {

const char* kEveryNode = R"yaml(stylc: 1
lights:
  behind: { direction: [0, 0, -1] }
  graze: { direction: [1, 0, 0] }
params: { curvature_scale: 1000000, thickness_range: 0.25 }
maps:
  ramp: { stops: [[0, 0.1], [0, 0.3], [1, 0.7], [1, 0.95]] }
  steps: { stops: [[0, 0], [0.5, 1]], interpolation: constant, resolution: 5 }
  paint: { stops: [[0, "#ff000000"], [0.5, "#00ff0080"], [1, "#0000ffff"]] }
noise:
  grain: { type: gradient, frequency: 4, octaves: 3, seed: 5 }
  cells: { type: cellular, frequency: 6, seed: 9 }
  streaks: { type: gradient, frequency: 12, lic: { field: gradient, length: 256, steps: 16 } }
  combed: { type: gradient, frequency: 12, lic: { field: tangent, length: 256, steps: 16 } }
layers:
  - { behavior: "map(diffuse(graze), ramp)", color_map: paint }
  - { behavior: "specular(behind) * silhouette", blend: multiply, color_map: paint }
  - { behavior: "screen(curvature, thickness, 0)", blend: screen }
  - { behavior: "invert(map(offset(diffuse(behind), grain, 16), steps))", blend: overlay, opacity: 0.5 }
  - { behavior: "multiply(offset(1, cells, 3), 1)", blend: add, color_map: paint }
  - { behavior: "texture(diffuse(graze), streaks)", blend: overlay, color_map: paint }
  - { behavior: "texture(silhouette, combed)", blend: screen, opacity: 0.7 }
)yaml";

}  // namespace

class HardCasesEveryNode : public GpuTest {};

TEST_F(HardCasesEveryNode, EveryNodeOnTheHardGBufferIsFiniteAndMatchesTheReference) {
  const stylc::CompileResult c = compile_text(kEveryNode);
  ASSERT_TRUE(c.ok);
  ASSERT_EQ(c.layout.lics.size(), 2u);
  UniformValues u;
  u.lights = {{0, 0, -1, 1}, {1, 0, 0, 1}};
  u.view = {1, 1, 1, 0};  // orthographic: `behind` is exactly -v
  u.curvature_scale = 1e6f;
  u.thickness_range = 0.25f;
  GBufferFixture f(c, hard_gbuffer(), u);
  for (const char* pass : {"pre0", "lic0", "lic1"}) EXPECT_TRUE(all_finite(f.output(pass))) << pass;
  EXPECT_TRUE(all_finite(f.color()));
  for (stylc::ir::NodeId id = 0; id < c.module.nodes.size(); ++id)
    EXPECT_TRUE(all_finite(f.node_view(id))) << "node " << id << " (" << stylc::ir::op_name(c.module.nodes[id].op) << ")";
  ValidationReport report = f.validate();
  EXPECT_TRUE(report.passed()) << report.text();
}

}  // namespace stylrun::test
