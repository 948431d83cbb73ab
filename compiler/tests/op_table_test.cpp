// The op table (stylc/ops.h) is consistent with the stages that consult it.
#include <gtest/gtest.h>

#include "emit/glsl_writer.h"
#include "emit/template_library.h"
#include "test_util.h"

namespace stylc::test {
namespace {

TEST(OpTable, NamesAreUniqueAndFound) {
  for (const ir::OpInfo* i = ir::op_table_begin(); i != ir::op_table_end(); ++i) {
    ASSERT_TRUE(ir::find_op(i->name).has_value()) << i->name;
    EXPECT_EQ(*ir::find_op(i->name), i->op);
    EXPECT_EQ(&ir::op_info(i->op), i);
  }
  EXPECT_FALSE(ir::find_op("frobnicate"));
}

TEST(OpTable, EveryParametrizationHasItsSnippetAndIsAcceptedByTheResolver) {
  TemplateLibrary templates;
  int count = 0;
  for (const ir::OpInfo* i = ir::op_table_begin(); i != ir::op_table_end(); ++i) {
    if (!i->parametrization) continue;
    ++count;
    ASSERT_NE(i->snippet, nullptr) << i->name;
    EXPECT_NO_THROW(templates.node(i->snippet)) << i->name;
    EXPECT_NO_THROW(templates.functions({i->snippet}, snippet_choices(Quality{}), snippet_values(Quality{}))) << i->name;
    // Named bare in a behavior, it resolves, lowers to its op and compiles.
    // `outside` is the distance beyond the silhouette: only in a layer drawn there.
    CompileResult r = compile_text(style_with(i->name, i->op == ir::Op::Outside ? "    extend: 8\n" : ""));
    ASSERT_TRUE(r.ok) << i->name << "\n" << r.diagnostics_text;
    EXPECT_EQ(r.module.nodes[r.module.layers[0].behavior].op, i->op);
  }
  EXPECT_EQ(count, 9);
}

TEST(OpTable, TheParamsOperationsReadAreTheModulesUniforms) {
  for (const ir::OpInfo* i = ir::op_table_begin(); i != ir::op_table_end(); ++i) {
    if (!i->param) continue;
    CompileResult r = compile_text(style_with(i->name));
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    ASSERT_TRUE(r.module.find_param(i->param).has_value()) << i->param;
    ASSERT_TRUE(r.resources.uniforms.has_value());
    bool found = false;
    for (const auto& s : r.resources.uniforms->semantics) found = found || s.param == i->param;
    EXPECT_TRUE(found) << i->name << " reads " << i->param;
  }
}

TEST(OpTable, AnalysisFollowsTheNeeds) {
  // silhouette needs the view vector (hence depth); thickness the back faces; noise the position.
  CompileResult r = compile_text(
      "stylc: 1\nnoise: { n: { type: gradient, frequency: 3 } }\n"
      "layers:\n  - behavior: silhouette\n  - { behavior: thickness, blend: multiply }\n"
      "  - { behavior: \"texture(silhouette, n)\", blend: screen }\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  EXPECT_TRUE(r.requirements.view_vector);
  for (GBuffer g : {GBuffer::Normal, GBuffer::Depth, GBuffer::BackDepth, GBuffer::Position})
    EXPECT_TRUE(r.requirements.gbuffer.count(g)) << gbuffer_name(g);
  EXPECT_FALSE(r.requirements.gbuffer.count(GBuffer::Tangent));
  EXPECT_TRUE(r.requirements.needs & ir::kNeedBackDepth);
  EXPECT_FALSE(r.requirements.needs & ir::kNeedNeighbours);
}

}  // namespace
}  // namespace stylc::test
