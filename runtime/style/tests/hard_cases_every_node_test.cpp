// The hard-case G-buffer (runtime/reference/hard_gbuffer.h) on the GPU through every pass of a
// style that uses every node kind, noise and both LIC fields included: every node's value, every
// pass output and the image are finite, and the image and behaviors match the reference (whose
// own test proves it finite on the same input).
#include <cmath>

#include "gbuffer_fixture.h"
#include "hard_gbuffer.h"
#include "style_test_support.h"

namespace stylrun::test {

class HardCasesEveryNode : public GpuTest {};

TEST_F(HardCasesEveryNode, EveryNodeOnTheHardGBufferIsFiniteAndMatchesTheReference) {
  const stylc::CompileResult c = compile_text(kEveryNodeStyle);
  ASSERT_TRUE(c.ok);
  ASSERT_EQ(c.module.passes.lics.size(), 2u);
  UniformValues u;
  u.lights = {{0, 0, -1, 1}, {1, 0, 0, 1}};
  u.view = {1, 1, 1, 0};  // orthographic: `behind` is exactly -v
  u.param("curvature_scale") = 1e6f;
  u.param("thickness_range") = 0.25f;
  GBufferFixture f(c, hard_gbuffer(), u);
  EXPECT_TRUE(prepass_values_finite(f.output("pre0"), f.seen()));
  for (const char* pass : {"lic0", "lic1"}) EXPECT_TRUE(all_finite(f.output(pass))) << pass;
  EXPECT_TRUE(all_finite(f.color()));
  for (stylc::ir::NodeId id = 0; id < c.module.nodes.size(); ++id)
    EXPECT_TRUE(all_finite(f.node_view(id))) << "node " << id << " (" << stylc::ir::op_name(c.module.nodes[id].op) << ")";
  ValidationReport report = f.validate();
  EXPECT_TRUE(report.passed()) << report.text();
}

}  // namespace stylrun::test
