// The op checklist (docs/compiler.md, "Adding an op"): every row of the compiler's op table is
// known to each place that must know it: the writers of every target, the CPU reference, the
// independent reference, the style generator, stylfit's candidates, the schema and the format's
// docs. Each failure names the list that lacks the op and the file to edit.
//
// The independent reference and the generator stay apart from the compiler: this test is the
// only thing that sees both sides, and it hands them style text, never compiler types.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>

#include "analytic_gbuffer.h"
#include "op_spellings.h"
#include "reference_evaluator.h"
#include "stylc/compiler.h"
#include "stylc/ops.h"
#include "style_reference.h"
#ifdef STYLC_OPS_WITH_STYLEGEN
#include "style_generator.h"
#include "style_model.h"
#endif
#ifdef STYLC_OPS_WITH_FIT
#include "stylfit/candidates.h"
#endif

namespace ops_checklist {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = STYLC_SOURCE_DIR;
const std::array<float, 9> kIdentity = {1, 0, 0, 0, 1, 0, 0, 0, 1};

std::vector<const stylc::ir::OpInfo*> table() {
  std::vector<const stylc::ir::OpInfo*> rows;
  for (const stylc::ir::OpInfo* i = stylc::ir::op_table_begin(); i != stylc::ir::op_table_end(); ++i) rows.push_back(i);
  return rows;
}

const OpSpelling* spelling_of(const std::string& op) {
  for (const OpSpelling& s : op_spellings())
    if (op == s.op) return &s;
  return nullptr;
}

std::string style_of(const OpSpelling& s) {
  std::string yaml = std::string("stylc: 1\n") + s.defs + "layers:\n  - behavior: \"" + s.behavior + "\"\n";
  if (*s.layer_keys) yaml += std::string("    ") + s.layer_keys + "\n";
  return yaml;
}

// A layer drawn beyond the silhouette: the format allows it in deferred mode only.
bool extends(const OpSpelling& s) { return std::string_view(s.layer_keys).find("extend:") != std::string_view::npos; }

stylc::CompileResult compile(const std::string& yaml, const std::string& target = "glsl",
                             stylc::ShadingMode mode = stylc::ShadingMode::Deferred, bool stop_after_glsl = false) {
  stylc::CompileOptions o;
  o.style_path = "op-checklist.yaml";
  o.style_text = yaml;
  o.target = target;
  o.mode = mode;
  o.stop_after_glsl = stop_after_glsl;
  o.output_path = "/nonexistent/op-checklist.glsl";
  return stylc::compile(o);
}

std::set<std::string> ops_in(const stylc::ir::Module& m) {
  std::set<std::string> names;
  for (const auto& n : m.nodes) names.insert(stylc::ir::op_name(n.op));
  return names;
}

// The ops whose spelling compiles; the first test reports the others.
std::vector<std::pair<const OpSpelling*, stylc::CompileResult>> compiled_spellings() {
  std::vector<std::pair<const OpSpelling*, stylc::CompileResult>> out;
  for (const stylc::ir::OpInfo* i : table())
    if (const OpSpelling* s = spelling_of(i->name)) out.emplace_back(s, compile(style_of(*s)));
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr const char* kAddIt = " (docs/compiler.md, \"Adding an op\", lists every place)";

TEST(OpChecklist, EveryOpHasASpellingThatCompilesToIt) {
  for (const stylc::ir::OpInfo* i : table()) {
    const OpSpelling* s = spelling_of(i->name);
    if (!s) {
      ADD_FAILURE() << "op '" << i->name
                    << "' of compiler/src/ops/op_table.cpp has no entry in tests/ops/op_spellings.cpp: "
                    << "add how a style writes it" << kAddIt;
      continue;
    }
    const stylc::CompileResult r = compile(style_of(*s));
    ASSERT_TRUE(r.ok) << "tests/ops/op_spellings.cpp: the style for op '" << i->name << "' does not compile:\n"
                      << r.diagnostics_text;
    EXPECT_TRUE(ops_in(r.module).count(i->name))
        << "tests/ops/op_spellings.cpp: behavior '" << s->behavior << "' compiles to no '" << i->name << "' node";
  }
  for (const OpSpelling& s : op_spellings())
    EXPECT_TRUE(stylc::ir::find_op(s.op))
        << "tests/ops/op_spellings.cpp names '" << s.op << "', which is not in the op table";
}

TEST(OpChecklist, EveryTargetAndModeEmitsEveryOp) {
  for (const auto& [s, deferred] : compiled_spellings()) {
    for (const std::string& target : stylc::target_names()) {
      const stylc::CompileResult r = compile(style_of(*s), target);
      // A target may refuse what it cannot run (Godot: screen-space passes) with a located
      // diagnostic; an internal error is a writer with no code for the op.
      if (!r.ok && stylc::target_takes_material_only(target) &&
          r.diagnostics_text.find("internal error") == std::string::npos)
        continue;
      EXPECT_TRUE(r.ok) << "op '" << s->op << "' for --target " << target
                        << ": the writer (compiler/src/emit/glsl_writer.cpp, its snippet in templates/nodes.glsl and "
                           "templates/lib/) or the back end does not handle it:\n"
                        << r.diagnostics_text;
    }
    const stylc::CompileResult forward = compile(style_of(*s), "glsl", stylc::ShadingMode::Forward);
    if (extends(*s)) {
      // docs/style-format.md, "Beyond the silhouette": a forward material does not reach there.
      EXPECT_FALSE(forward.ok) << "op '" << s->op << "': a layer with 'extend' compiled in forward mode";
      EXPECT_NE(forward.diagnostics_text.find("op-checklist.yaml:3:"), std::string::npos) << forward.diagnostics_text;
      EXPECT_NE(forward.diagnostics_text.find("beyond the silhouette ('extend')"), std::string::npos)
          << forward.diagnostics_text;
      EXPECT_EQ(forward.diagnostics_text.find("internal error"), std::string::npos) << forward.diagnostics_text;
      continue;
    }
    EXPECT_TRUE(forward.ok) << "op '" << s->op << "' in forward mode (compiler/src/emit/glsl_writer.cpp, "
                            << "compiler/src/passes/forward_inputs.cpp):\n"
                            << forward.diagnostics_text;
  }
}

// The analytic sphere of the CPU reference's own tests, small: every G-buffer image is filled.
struct Frame {
  stylrun::AnalyticCamera cam;
  stylrun::GBufferImages g;
  Frame() {
    cam.width = cam.height = 40;
    g = stylrun::sphere_gbuffer(cam, 1.0, 4.0);
  }
};

TEST(OpChecklist, TheCpuReferenceEvaluatesEveryOp) {
  const Frame f;
  for (const auto& [s, c] : compiled_spellings()) {
    if (!c.ok) continue;
    const stylrun::UniformValues u =
        stylrun::default_uniforms(c.style, kIdentity, static_cast<float>(f.cam.tan_half_fov_y), 1.0f);
    stylrun::ReferenceImage ref;
    try {
      ref = stylrun::evaluate_reference(c, f.g, u, {.map_bias = 0, .map_allowance = 1e-3}, true);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "op '" << s->op
                    << "': the CPU reference (runtime/reference/reference_evaluator.cpp) throws: " << e.what();
      continue;
    }
    // A formula the reference lacks reads as 0 (or does not read at all): the op must be finite,
    // in [0, 1], and not 0 everywhere on the sphere (and around it, for a layer drawn beyond the
    // silhouette: `outside` is 0 on the object).
    for (size_t id = 0; id < c.module.nodes.size(); ++id) {
      if (stylc::ir::op_name(c.module.nodes[id].op) != std::string(s->op)) continue;
      int covered = 0, nonzero = 0, bad = 0;
      for (int y = 0; y < f.g.height; ++y)
        for (int x = 0; x < f.g.width; ++x) {
          if (!f.g.covered(x, y) && !extends(*s)) continue;
          const double v = ref.nodes[id][f.g.pixel(x, y)];
          covered += f.g.covered(x, y);
          nonzero += v != 0;
          bad += !(v >= 0 && v <= 1);
        }
      EXPECT_GT(covered, 100);
      EXPECT_EQ(bad, 0) << "op '" << s->op
                        << "': runtime/reference/reference_evaluator.cpp gives values outside [0, 1]";
      EXPECT_GT(nonzero, 0) << "op '" << s->op << "': runtime/reference/reference_evaluator.cpp gives 0 at every pixel "
                            << "(its formula missing from node()?)";
    }
  }
}

// The sphere's images as stylrun --debug-views writes them, for the independent reference.
independent::GBufferImages independent_frame(const Frame& f) {
  independent::GBufferImages out;
  const int w = f.g.width, h = f.g.height;
  auto image = [&](const std::vector<float>& pixels, int channels) {
    return independent::Image{w, h, channels, pixels};
  };
  out.normal = image(f.g.normal, 4);
  out.depth = image(f.g.depth, 1);
  out.back_depth = image(f.g.back_depth, 1);
  out.position = image(f.g.position, 4);
  std::vector<float> view(static_cast<size_t>(w) * h * 4, 0.0f);
  const double tan_y = f.cam.tan_half_fov_y;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t p = f.g.pixel(x, y);
      const double d = f.g.depth[p], ndc_x = (x + 0.5) / w * 2 - 1, ndc_y = 1 - (y + 0.5) / h * 2;
      view[p * 4 + 0] = static_cast<float>(ndc_x * tan_y * d);
      view[p * 4 + 1] = static_cast<float>(ndc_y * tan_y * d);
      view[p * 4 + 2] = static_cast<float>(-d);
      view[p * 4 + 3] = f.g.normal[p * 4 + 3];
    }
  out.view_position = image(view, 4);
  return out;
}

TEST(OpChecklist, TheIndependentReferenceEvaluatesEveryOp) {
  const Frame f;
  const independent::GBufferImages g = independent_frame(f);
  const fs::path dir = fs::path(testing::TempDir()) / "op-checklist";
  fs::create_directories(dir);
  // shadow(L)'s rays: the frame's unit sphere, inscribed (convex: it shadows nothing of itself).
  const independent::RayScene sphere(independent::uv_sphere(1.0, 48, 96));
  for (const auto& [s, c] : compiled_spellings()) {
    if (!c.ok) continue;
    const fs::path path = dir / (std::string(s->op) + ".yaml");
    std::ofstream(path) << style_of(*s);
    std::string why;
    std::optional<independent::StyleReference> ref;
    try {
      ref = independent::StyleReference::load(path, {1, 0, 0, 0, 1, 0, 0, 0, 1}, why, true);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (!ref) {
      ADD_FAILURE() << "op '" << s->op << "': the independent reference (tests/independent/style_reference.cpp) "
                    << "cannot read '" << s->behavior << "': " << why;
      continue;
    }
    ref->set_frame(g, {0, 0, 0}, 1.0);
    ref->set_scene(&sphere);
    const stylrun::UniformValues u =
        stylrun::default_uniforms(c.style, kIdentity, static_cast<float>(f.cam.tan_half_fov_y), 1.0f);
    stylrun::ReferenceImage cpu;
    try {
      cpu = stylrun::evaluate_reference(c, f.g, u);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "op '" << s->op << "': no CPU reference to compare the independent one with (see "
                    << "TheCpuReferenceEvaluatesEveryOp): " << e.what();
      continue;
    }
    try {
      double worst = 0, sum = 0;
      size_t pixels = 0, apart = 0;
      for (int y = 0; y < f.g.height; ++y)
        for (int x = 0; x < f.g.width; ++x) {
          // A layer drawn beyond the silhouette (extend) is compared there too.
          if (!f.g.covered(x, y) && !ref->draws_outside()) continue;
          const independent::Value v = ref->shade(x, y);
          double e = 0;
          for (int k = 0; k < 4; ++k) e = std::max(e, std::abs(v[k] - cpu.color[f.g.pixel(x, y) * 4 + k]));
          worst = std::max(worst, e);
          sum += e;
          ++pixels;
          apart += e >= 1e-4;
        }
      if (std::string_view(s->op) == "sculpt") {
        // The CPU reference follows the jump flood, the independent one the exact transform: where
        // contour pixels are equally near, each may take another c(p), and near the centre of the
        // check's small sphere (20 pixels across its radius) every contour pixel nearly is, so the
        // two centre lines may lie a pixel apart, which moves sculpt by up to 1/20 around them.
        // Measured: mean 0.0079, worst 0.053 (a wrong formula is off by far more everywhere).
        EXPECT_LT(sum / static_cast<double>(pixels), 3.0 / 255) << "op 'sculpt': mean " << sum / static_cast<double>(pixels)
                                                                << ", worst " << worst << ", " << apart << " of " << pixels;
        EXPECT_LT(worst, 0.1) << "op 'sculpt'";
      } else {
        // Two statements of one formula on one frame: they agree to a few 1e-7 (float inputs read
        // in double by both); the bar leaves room for another compiler's rounding.
        EXPECT_LT(worst, 1e-4) << "op '" << s->op << "': tests/independent/style_reference.cpp and "
                               << "runtime/reference/reference_evaluator.cpp disagree on '" << s->behavior << "'";
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "op '" << s->op << "': the independent reference (tests/independent/style_reference.cpp, "
                    << "StyleReference::eval) does not evaluate '" << s->behavior << "': " << e.what();
    }
  }
}

// Every op is in the union of some lists' modules, or on the list of those left out, with a reason.
void expect_covered(const std::set<std::string>& used, const std::vector<std::pair<std::string, std::string>>& left_out,
                    const std::string& what, const std::string& file, const std::string& list) {
  std::set<std::string> out;
  for (const auto& [op, reason] : left_out) {
    EXPECT_TRUE(stylc::ir::find_op(op)) << file << ": " << list << " names '" << op
                                        << "', which is not in the op table";
    EXPECT_FALSE(reason.empty()) << file << ": " << list << " gives no reason for '" << op << "'";
    EXPECT_FALSE(used.count(op)) << file << ": " << list << " says '" << op << "' is left out, but " << what
                                 << " use it";
    out.insert(op);
  }
  for (const stylc::ir::OpInfo* i : table())
    EXPECT_TRUE(used.count(i->name) || out.count(i->name))
        << "op '" << i->name << "': " << what << " never use it: add it to " << file << ", or to " << list
        << " there with the reason" << kAddIt;
}

#ifdef STYLC_OPS_WITH_STYLEGEN
TEST(OpChecklist, TheStyleGeneratorDrawsEveryOp) {
  std::set<std::string> used;
  int compiled = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const stylc::CompileResult r =
        compile(stylegen::to_yaml(stylegen::generate(seed)), "glsl", stylc::ShadingMode::Deferred, true);
    if (!r.ok) continue;  // the generator's own tests (stylegen.*) hold it to valid styles
    ++compiled;
    for (const std::string& op : ops_in(r.module)) used.insert(op);
  }
  EXPECT_GT(compiled, 250);
  std::vector<std::pair<std::string, std::string>> left_out;
  for (const auto& n : stylegen::ops_not_generated()) left_out.emplace_back(n.op, n.reason);
  expect_covered(used, left_out, "300 generated styles", "tests/stylegen/style_generator.cpp", "ops_not_generated()");
}
#endif

#ifdef STYLC_OPS_WITH_FIT
TEST(OpChecklist, StylfitsCandidatesUseEveryOp) {
  const stylfit::CandidateSet set = stylfit::make_candidates({"key"}, 1.0, true);
  std::set<std::string> used;
  for (size_t start = 0; start < set.list.size(); start += 60) {
    std::vector<size_t> which;
    for (size_t k = start; k < std::min(set.list.size(), start + 60); ++k) which.push_back(k);
    const std::string yaml = stylfit::candidates_style(set, which, {"key"});
    const stylc::CompileResult r = compile(yaml, "glsl", stylc::ShadingMode::Deferred, true);
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    for (const std::string& op : ops_in(r.module)) used.insert(op);
  }
  std::vector<std::pair<std::string, std::string>> left_out;
  for (const auto& n : stylfit::ops_not_candidates()) left_out.emplace_back(n.op, n.reason);
  expect_covered(used, left_out, "stylfit's candidates", "fit/src/candidates.cpp", "ops_not_candidates()");
}
#endif

// The spellings' styles, for schema.op_spellings (tests/schema/validate_styles.py) to validate
// against docs/style-format.schema.json: the schema accepts each op where a style writes it.
TEST(OpChecklist, WritesEverySpellingsStyleForTheSchema) {
  const fs::path dir = STYLC_OP_SPELLINGS_DIR;
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") fs::remove(entry.path());
  for (const OpSpelling& s : op_spellings()) {
    std::ofstream out(dir / (std::string(s.op) + ".yaml"));
    out << "# op '" << s.op << "' as tests/ops/op_spellings.cpp writes it\n" << style_of(s);
    ASSERT_TRUE(out.good()) << dir;
  }
}

TEST(OpChecklist, TheSchemaNamesEveryOp) {
  const nlohmann::json schema = nlohmann::json::parse(read_text(kSource / "docs/style-format.schema.json"));
  for (const stylc::ir::OpInfo* i : table()) {
    const OpSpelling* s = spelling_of(i->name);
    if (!s) continue;
    const nlohmann::json::json_pointer at(s->schema_pointer);
    if (!schema.contains(at)) {
      ADD_FAILURE() << "op '" << i->name << "': docs/style-format.schema.json has nothing at " << s->schema_pointer
                    << " (tests/ops/op_spellings.cpp says it is there)" << kAddIt;
      continue;
    }
    if (s->schema_term) {
      EXPECT_NE(schema.at(at).get<std::string>().find(s->schema_term), std::string::npos)
          << "op '" << i->name << "': docs/style-format.schema.json, " << s->schema_pointer << ", does not name '"
          << s->schema_term << "'" << kAddIt;
    }
  }
}

TEST(OpChecklist, TheFormatDocsStateEveryOp) {
  const std::string docs = read_text(kSource / "docs/style-format.md");
  ASSERT_FALSE(docs.empty());
  for (const stylc::ir::OpInfo* i : table()) {
    if (const OpSpelling* s = spelling_of(i->name)) {
      EXPECT_NE(docs.find(s->docs_term), std::string::npos)
          << "op '" << i->name << "': docs/style-format.md does not state '" << s->docs_term << "'" << kAddIt;
    }
  }
}

TEST(OpChecklist, TheFuzzDictionarySpellsEveryOp) {
  const std::string dict = read_text(kSource / "tests/fuzz/style.dict");
  ASSERT_FALSE(dict.empty());
  for (const stylc::ir::OpInfo* i : table()) {
    if (const OpSpelling* s = spelling_of(i->name)) {
      EXPECT_NE(dict.find("=\"" + std::string(s->fuzz_token) + "\""), std::string::npos)
          << "op '" << i->name << "': tests/fuzz/style.dict has no entry \"" << s->fuzz_token << "\"" << kAddIt;
    }
  }
}

}  // namespace
}  // namespace ops_checklist
