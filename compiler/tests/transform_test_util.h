#pragma once
// Transform tests compare the IR's text before and after one pass, as Tint's IR tests do.
#include <gtest/gtest.h>

#include "test_util.h"

namespace stylc::test {

struct PassFixture {
  explicit PassFixture(const std::string& yaml) : lowered(lower_text(yaml)), maps(lowered.style, diags), ctx{lowered.style, maps} {}
  std::string before() const { return ir_text(lowered.module, lowered.style); }
  std::string show(const ir::Module& m) const {
    EXPECT_EQ(ir::verify(m, lowered.style), "");
    return ir_text(m, lowered.style);
  }
  Lowered lowered;
  Diagnostics diags;
  MapTable maps;
  TransformContext ctx;
};

}  // namespace stylc::test
