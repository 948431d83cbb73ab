#include "stylc/diagnostics.h"

#include <gtest/gtest.h>

#include "stylc/source.h"

namespace stylc {

TEST(Diagnostics, FormatsLocationCaretAndNotesInSourceOrder) {
  Source src("s.yaml", "a: 1\nlayers:\n  - behavior: difuse\n");
  Diagnostics d;
  d.error(Span{3, 15, 6}, "unknown name 'difuse' in behavior");
  auto& first = d.error(Span{1, 1, 1}, "first");
  Diagnostics::note(first, Span{2, 1, 6}, "see here");
  EXPECT_EQ(d.format(src),
            "s.yaml:1:1: error: first\n"
            " 1 | a: 1\n"
            "   | ^\n"
            "s.yaml:2:1: note: see here\n"
            " 2 | layers:\n"
            "   | ^~~~~~\n"
            "s.yaml:3:15: error: unknown name 'difuse' in behavior\n"
            " 3 |   - behavior: difuse\n"
            "   |               ^~~~~~\n");
  EXPECT_EQ(d.error_count(), 2u);
}

TEST(Diagnostics, CaretNeverRunsPastTheLine) {
  Source src("s.yaml", "ab\n");
  Diagnostics d;
  d.error(Span{1, 2, 50}, "x");
  d.error(Span{9, 1, 1}, "beyond the file");
  std::string out = d.format(src);
  EXPECT_NE(out.find("   |  ^\n"), std::string::npos) << out;
  EXPECT_NE(out.find("s.yaml:9:1: error: beyond the file\n"), std::string::npos);
}

}  // namespace stylc
