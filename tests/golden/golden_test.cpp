// Golden files. For every style in tests/golden/good/ and styles/: the optimized IR and the GLSL
// are compared with NAME.ir and NAME.glsl; for every style in tests/golden/bad/: the full
// diagnostic text with NAME.diag. A golden GLSL is itself compiled with glslang and validated, so
// a regenerated golden can never bless broken code.
//
// Regenerate with `build/bin/stylc_golden_tests --update` (or scripts/update-goldens.sh), then
// read the diff before committing it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <map>

#include "stylc/spirv.h"
#include "stylc/compiler.h"

namespace fs = std::filesystem;

namespace {

bool g_update = false;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Compares `actual` with the golden file, or rewrites it in update mode.
void check_golden(const fs::path& golden, const std::string& actual) {
  if (g_update) {
    write(golden, actual);
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run stylc_golden_tests --update";
  EXPECT_EQ(read(golden), actual) << "golden " << golden << " differs; if the change is intended, run --update";
}

stylc::CompileResult compile_file(const fs::path& style) {
  stylc::CompileOptions o;
  o.style_path = style.generic_string();
  o.output_path = "out/" + style.stem().string() + ".glsl";
  return stylc::compile(o);
}

struct Case {
  fs::path style;
  fs::path golden_dir;
};

std::vector<Case> cases_in(const fs::path& inputs, const fs::path& goldens) {
  std::vector<Case> out;
  if (!fs::exists(inputs)) return out;
  for (const auto& e : fs::directory_iterator(inputs))
    if (e.path().extension() == ".yaml") out.push_back({fs::relative(e.path()), goldens});
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.style < b.style; });
  return out;
}

// A jump pass's text with its step and its place in the flood masked: "jump pass 2 of 7",
// "step 32", "32 away", "step = 32".
std::string without_step(std::string glsl) {
  for (const char* pattern : {R"((jump pass )\d+)", R"((, step )\d+)", R"((texels )\d+( away))", R"((const int step = )\d+)"})
    glsl = std::regex_replace(glsl, std::regex(pattern), "$1N$2");
  return glsl;
}

int step_of(const std::string& glsl) {
  std::smatch m;
  static const std::regex step(R"(const int step = (\d+);)");
  return std::regex_search(glsl, m, step) ? std::stoi(m[1]) : -1;
}

class GoodStyle : public testing::Test {
 public:
  explicit GoodStyle(Case c) : c_(std::move(c)) {}
  void TestBody() override {
    stylc::CompileResult r = compile_file(c_.style);
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    const fs::path base = c_.golden_dir / c_.style.stem();
    check_golden(base.string() + ".ir", r.ir_text);
    // Every pass: the style pass is NAME.glsl, a LIC style's others NAME.pre.glsl, NAME.lic0.glsl...
    // A flood's jump passes after its first differ from it only in their step, which halves: they
    // are checked against it rather than held as near-copies (NAME.contour_jump0.glsl is the golden).
    std::map<std::string, const stylc::PassArtifact*> first_jump;
    for (const stylc::PassArtifact& pass : r.passes) {
      const bool jump = pass.kind.size() > 5 && pass.kind.ends_with("_jump");
      if (jump && pass.index > 0) {
        const stylc::PassArtifact& first = *first_jump.at(pass.kind);
        EXPECT_EQ(without_step(pass.glsl), without_step(first.glsl)) << pass.name;
        EXPECT_EQ(step_of(pass.glsl), step_of(first.glsl) >> pass.index) << pass.name;
        std::string log;
        auto words = stylc::compile_glsl_fragment(pass.glsl, log);
        ASSERT_TRUE(words) << pass.name << " does not compile:\n" << log;
        EXPECT_EQ(stylc::validate_spirv(*words), "") << pass.name;
        continue;
      }
      if (jump) first_jump[pass.kind] = &pass;
      const std::string file = base.string() + (pass.kind == "style" ? "" : "." + pass.name) + ".glsl";
      check_golden(file, pass.glsl);
      std::string log;
      auto words = stylc::compile_glsl_fragment(read(file), log);
      ASSERT_TRUE(words) << file << " does not compile:\n" << log;
      EXPECT_EQ(stylc::validate_spirv(*words), "") << file;
    }
  }

 private:
  Case c_;
};

// Metal has no compiler on Debian: its output is held by goldens (tests/golden/msl/), one per
// pass, for a few example styles that between them use every G-buffer channel, noise, LIC and
// its passes, curvature and thickness.
class MetalStyle : public testing::Test {
 public:
  explicit MetalStyle(fs::path style) : style_(std::move(style)) {}
  void TestBody() override {
    stylc::CompileOptions o;
    o.style_path = style_.generic_string();
    o.output_path = "out/" + style_.stem().string() + ".metal";
    o.target = "msl";
    stylc::CompileResult r = stylc::compile(o);
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    const fs::path base = fs::path("tests/golden/msl") / style_.stem();
    for (const stylc::PassArtifact& pass : r.passes) {
      check_golden(base.string() + (pass.kind == "style" ? "" : "." + pass.name) + ".metal", pass.file);
      EXPECT_NE(pass.file.find("fragment main0_out main0("), std::string::npos) << "the entry point the manifest names";
    }
  }

 private:
  fs::path style_;
};

class BadStyle : public testing::Test {
 public:
  explicit BadStyle(Case c) : c_(std::move(c)) {}
  void TestBody() override {
    stylc::CompileResult r = compile_file(c_.style);
    EXPECT_FALSE(r.ok) << c_.style << " compiled";
    EXPECT_TRUE(r.diagnostics.has_errors());
    check_golden((c_.golden_dir / c_.style.stem()).string() + ".diag", r.diagnostics_text);
  }

 private:
  Case c_;
};

std::string test_name(const fs::path& p) {
  std::string s = p.stem().string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--update") g_update = true;
  for (const Case& c : cases_in("tests/golden/good", "tests/golden/good"))
    testing::RegisterTest("Good", test_name(c.style).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [c]() -> testing::Test* { return new GoodStyle(c); });
  for (const Case& c : cases_in("styles", "tests/golden/styles"))
    testing::RegisterTest("Example", test_name(c.style).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [c]() -> testing::Test* { return new GoodStyle(c); });
  for (const char* style : {"toon", "edge-light", "woven", "brushed-metal", "translucent", "toon-shadow"})
    testing::RegisterTest("Metal", test_name(style).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [style]() -> testing::Test* { return new MetalStyle(fs::path("styles") / (std::string(style) + ".yaml")); });
  for (const Case& c : cases_in("tests/golden/bad", "tests/golden/bad"))
    testing::RegisterTest("Bad", test_name(c.style).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [c]() -> testing::Test* { return new BadStyle(c); });
  return RUN_ALL_TESTS();
}
