#pragma once
// Transform tests compare the IR's text before and after one pass, as Tint's IR tests do.
#include <gtest/gtest.h>

#include "test_util.h"

namespace stylc::test {

struct PassFixture {
  explicit PassFixture(const std::string& yaml) : lowered(lower_text(yaml)), maps(lowered.module, diags), ctx{maps} {}
  std::string before() const { return ir_text(lowered.module); }
  std::string show(const ir::Module& m) const {
    EXPECT_EQ(ir::verify(m), "");
    return ir_text(m);
  }
  Lowered lowered;
  Diagnostics diags;
  MapTable maps;
  TransformContext ctx;
};

}  // namespace stylc::test
