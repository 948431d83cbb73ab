// Styles the generator found stylc bugs with, minimized, in regressions/*.yaml. Each must pass
// the whole check (compile, render with zero validation messages, finite, reference). A file
// whose header has `# known-bug:` is a bug not fixed yet: it runs only in the disabled test
// (ctest lists it as disabled; run it with --gtest_also_run_disabled_tests), and when it
// passes there the marker, and the matching entry of known_bugs.cpp, go.
//
// Header lines: `# scene: MESH AZIMUTH ELEVATION` (default builtin:knot 30 20).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sample.h"
#include "style_check.h"
#include "test_support.h"

namespace stylegen {
namespace {

struct Case {
  std::string path, yaml;
  Scene scene{"builtin:knot", 30, 20};
  bool known_bug = false;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& e : std::filesystem::directory_iterator(STYLEGEN_REGRESSION_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    Case c;
    c.path = e.path().string();
    std::ifstream in(e.path());
    std::ostringstream text;
    text << in.rdbuf();
    c.yaml = text.str();
    std::istringstream lines(c.yaml);
    for (std::string line; std::getline(lines, line) && line.rfind('#', 0) == 0;) {
      if (line.rfind("# known-bug:", 0) == 0) c.known_bug = true;
      if (line.rfind("# scene:", 0) == 0) {
        std::istringstream s(line.substr(8));
        s >> c.scene.mesh >> c.scene.azimuth_deg >> c.scene.elevation_deg;
      }
    }
    out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.path < b.path; });
  return out;
}

void check_all(bool known_bugs) {
  StyleChecker checker(stylrun::test::gpu(), {kImageSize});
  int run = 0;
  for (const Case& c : cases()) {
    if (c.known_bug != known_bugs) continue;
    const CheckResult r = checker.check(c.yaml, c.scene, true, c.path);
    EXPECT_TRUE(r.ok) << c.path << ": failed at " << r.stage << "\n" << r.message;
    ++run;
  }
  if (run == 0) GTEST_SKIP() << "no such case in " << STYLEGEN_REGRESSION_DIR;
  std::printf("%d regression case(s)\n", run);
}

}  // namespace

TEST(Regressions, FixedBugsStayFixed) { check_all(false); }

TEST(Regressions, DISABLED_OpenBugs) { check_all(true); }

}  // namespace stylegen
