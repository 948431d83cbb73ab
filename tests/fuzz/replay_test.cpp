// The fuzz contract (fuzz_contract.h) in the normal build: every input the fuzzer ever broke
// stylc with (regressions/, minimized, one file each, named after the bug), a few interesting
// minimized corpus entries, and every bad-input golden, each compiled as the fuzz target does.
// A broken contract (internal compiler error, failure without a diagnostic, success without
// SPIR-V) fails the test; a crash or a sanitizer report (in build-sanitized) fails it harder.
// A regression named valid-* must also compile: it guards a fix against rejecting good input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fuzz_contract.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs() {
  std::vector<fs::path> out;
  for (const char* dir : {"tests/fuzz/regressions", "tests/golden/bad"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() != ".diag" && e.path().filename() != "README.md")
        out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FuzzReplay, CorpusIsThere) {
  // Guards against an empty loop below (a wrong working directory would pass vacuously).
  size_t regressions = 0;
  for (const fs::path& p : inputs()) regressions += p.parent_path().filename() == "regressions";
  EXPECT_GE(regressions, 1u);
  EXPECT_GE(inputs().size(), 10u);
}

TEST(FuzzReplay, EveryInputKeepsTheContract) {
  for (const fs::path& p : inputs()) {
    SCOPED_TRACE(p.string());
    bool compiled = false;
    EXPECT_EQ(stylc::fuzz::check_contract(read(p), &compiled), "") << p;
    bool front_end_compiled = false;
    EXPECT_EQ(stylc::fuzz::check_front_end_contract(read(p), &front_end_compiled), "") << p;
    EXPECT_EQ(front_end_compiled, compiled) << p << ": only the back end may fail, and it never should";
    // valid-*: the legitimate neighbour of a fixed bug (the fix must not reject it).
    if (p.filename().string().rfind("valid-", 0) == 0) EXPECT_TRUE(compiled) << p << " no longer compiles";
    // Bad-input goldens must keep failing (their .diag says how).
    if (p.parent_path().filename() == "bad") EXPECT_FALSE(compiled) << p << " compiled";
  }
}

}  // namespace
