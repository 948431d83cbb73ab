// The distance passes' hard cases (runtime/reference/distance_hard_gbuffers.h) on the GPU, every
// pass of the style in order: every node's view and the image are finite, and the behaviors and
// the image match the CPU twin, beyond the silhouette too.
#include "distance_hard_gbuffers.h"
#include "gbuffer_fixture.h"
#include "style_test_support.h"

namespace stylrun::test {

class HardCasesDistance : public GpuTest {};

TEST_F(HardCasesDistance, EveryCaseIsFiniteAndMatchesTheTwin) {
  for (const std::string& style : {std::string(kDistanceStyle), distance_style_half()}) {
    const stylc::CompileResult c = compile_text(style);
    ASSERT_TRUE(c.ok);
    UniformValues u;
    u.lights = {{0.3f, 0.4f, 0.866f, 1}};
    u.view = {0.27f, 0.27f, 0, 0};
    for (const NamedGBuffer& h : distance_hard_gbuffers()) {
      GBufferFixture f(c, h.g, u);
      EXPECT_TRUE(all_finite(f.color())) << h.name;
      for (const char* pass : {"contour", "centre"}) EXPECT_TRUE(all_finite(f.output(pass))) << h.name << " " << pass;
      for (stylc::ir::NodeId id = 0; id < c.module.nodes.size(); ++id)
        EXPECT_TRUE(all_finite(f.node_view(id)))
            << h.name << ": node " << id << " (" << stylc::ir::op_name(c.module.nodes[id].op) << ")";
      ValidationReport report = f.validate();
      EXPECT_TRUE(report.passed()) << h.name << "\n" << report.text();
      // With no object nothing is drawn: the image is transparent.
      if (h.name == "no object") {
        for (float v : f.color().pixels) EXPECT_EQ(v, 0.0f);
      }
    }
  }
}

}  // namespace stylrun::test
