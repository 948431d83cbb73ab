// The param table (stylc/params.h) against every stage that reads, packs or writes params: for
// each row, a style setting it to a value other than its default, and that value where each
// stage keeps it. A row added to the table that one of them does not know fails here, naming the
// param and the stage (docs/compiler.md, "Adding a param"). Then each packer given a param name
// the table does not have: an error naming it, never another param's value.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "stylc/compiler.h"
#include "stylc/ops.h"
#include "stylc/params.h"
#include "style_generator.h"
#include "style_model.h"
#include "style_reference.h"
#include "stylfit/candidates.h"
#include "stylrun/style_plan.h"
#include "stylrun/style_renderer.h"
#include "stylrun/validation.h"
#include "uniform_values.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::array<float, 9> kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A value inside the row's range, exact in float, and not its default.
double other_value(const stylc::ParamInfo& p) {
  const double v = p.default_value == 2.375 ? 3.25 : 2.375;
  return v <= p.hi ? v : p.hi;
}

// The base parametrization that reads the param: a param no behavior reads never becomes a uniform.
const char* reader_of(const char* param) {
  for (const stylc::ir::OpInfo* o = stylc::ir::op_table_begin(); o != stylc::ir::op_table_end(); ++o)
    if (o->param && o->parametrization && std::strcmp(o->param, param) == 0) return o->name;
  return nullptr;
}

stylc::CompileResult compile(const std::string& text) {
  stylc::CompileOptions o;
  o.style_path = "params-test.yaml";
  o.style_text = text;
  return stylc::compile(o);
}

std::string style_setting(const std::string& name, double value, const char* behavior) {
  std::ostringstream s;
  s << "stylc: 1\nparams:\n  " << name << ": " << value << "\nlayers:\n  - behavior: " << behavior << "\n";
  return s.str();
}

const json* param_member(const json& manifest, const std::string& name) {
  for (const json& m : manifest.at("uniforms").at("members"))
    if (m.at("semantic") == "param" && m.at("param") == name) return &m;
  return nullptr;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

class EveryStage : public testing::TestWithParam<size_t> {};

TEST_P(EveryStage, GivesTheValueTheStyleSets) {
  const stylc::ParamInfo& p = stylc::kParamTable[GetParam()];
  const std::string name = p.name;
  const double v = other_value(p);
  ASSERT_NE(v, p.default_value);
  ASSERT_TRUE(p.lo_open ? v > p.lo : v >= p.lo) << name;
  const char* behavior = reader_of(p.name);
  ASSERT_NE(behavior, nullptr) << "no base parametrization of the op table reads param " << name;
  const std::string text = style_setting(name, v, behavior);

  // The resolver, lowering and the manifest.
  const stylc::CompileResult c = compile(text);
  ASSERT_TRUE(c.ok) << c.diagnostics_text;
  EXPECT_EQ(c.style.params.at(GetParam()).value, v) << "resolver";
  const auto in_module = c.module.find_param(name);
  ASSERT_TRUE(in_module) << "lowering dropped " << name;
  EXPECT_EQ(c.module.param(*in_module).value, v) << "lowering";
  const json manifest = json::parse(c.manifest);
  const json* member = param_member(manifest, name);
  ASSERT_NE(member, nullptr) << "the manifest has no member for " << name;
  EXPECT_EQ(member->at("name"), name) << "the uniform member is named after the param";
  EXPECT_EQ(member->at("default").get<double>(), v) << "manifest";
  const size_t offset = member->at("offset");

  // The reference's packer (stylrun::pack_uniforms, the GPU upload of --validate and stylfit).
  const stylrun::UniformValues u = stylrun::default_uniforms(c.style, kIdentity, 1, 1);
  EXPECT_EQ(u.param(name), static_cast<float>(v)) << "default_uniforms";
  const std::vector<uint8_t> bytes = stylrun::pack_uniforms(c.resources, u);
  float packed = 0;
  ASSERT_LE(offset + sizeof packed, bytes.size());
  std::memcpy(&packed, bytes.data() + offset, sizeof packed);
  EXPECT_EQ(packed, static_cast<float>(v)) << "pack_uniforms";

  // The runtime: its manifest reader (the renderer packs each member's default from it), and the
  // frame's params as --validate hands them to the reference.
  const stylrun::StylePlan plan = stylrun::plan_from(c);
  bool found = false;
  for (const stylrun::UniformMember& m : plan.uniforms)
    if (m.semantic == "param" && m.param == name) {
      found = true;
      EXPECT_EQ(m.default_value, static_cast<float>(v)) << "stylrun's manifest reader";
      EXPECT_EQ(m.offset, offset);
    }
  EXPECT_TRUE(found) << "stylrun's plan has no member for " << name;
  stylrun::FrameUniforms frame;
  frame.params[name] = static_cast<float>(v);
  EXPECT_EQ(stylrun::reference_uniforms(c.style, frame).param(name), static_cast<float>(v)) << "reference_uniforms";

  // The independent reference, from the file as written.
  const fs::path file = fs::path(testing::TempDir()) / ("params-test-" + name + ".yaml");
  std::ofstream(file) << text;
  std::string why;
  const auto ref = independent::StyleReference::load(file, {1, 0, 0, 0, 1, 0, 0, 0, 1}, why);
  ASSERT_TRUE(ref) << why;
  EXPECT_EQ(ref->param(name), v) << "independent reference";

  // stylfit: values to try, on the candidate that reads the param.
  const stylfit::CandidateSet set = stylfit::make_candidates({"key"}, 2.0, false);
  EXPECT_FALSE(set.param_values[GetParam()].empty()) << "stylfit tries no value of " << name;
  bool tried = false;
  for (const stylfit::Candidate& cand : set.list) tried = tried || (cand.params[GetParam()] >= 0 && cand.behavior == behavior);
  // Unless its reader is not a candidate, with the reason (compiler.op_checklist holds that list).
  bool not_a_candidate = false;
  for (const stylfit::NotACandidate& n : stylfit::ops_not_candidates())
    not_a_candidate |= std::strcmp(n.op, behavior) == 0;
  EXPECT_EQ(tried, !not_a_candidate) << "stylfit candidate " << behavior << " reading " << name
                                     << (not_a_candidate ? ", which ops_not_candidates() lists" : ": none");

  // The style generator: it writes the param, inside the table's range.
  bool generated = false;
  for (const stylegen::ParamGrammar& g : stylegen::param_grammar()) {
    if (g.name != name) continue;
    generated = true;
    stylegen::Rng r(GetParam());
    for (int i = 0; i < 200; ++i) {
      const double x = g.draw(r);
      EXPECT_TRUE((p.lo_open ? x > p.lo : x >= p.lo) && x <= p.hi) << "the generator draws " << name << " = " << x;
    }
  }
  EXPECT_TRUE(generated) << "the style generator never writes " << name;
  stylegen::StyleModel model;
  model.params = {{name, v}};
  EXPECT_NE(stylegen::to_yaml(model).find("params:\n  " + name + ": "), std::string::npos);

  // The JSON schema and the format's documentation.
  const json schema = json::parse(read_file(fs::path(STYLC_SOURCE_DIR) / "docs/style-format.schema.json"));
  const json& prop = schema.at("properties").at("params").at("properties");
  ASSERT_TRUE(prop.contains(name)) << "the schema does not know " << name;
  const json& s = prop.at(name);
  EXPECT_EQ(s.at("type"), "number");
  EXPECT_EQ(s.at("default").get<double>(), p.default_value);
  EXPECT_EQ(s.at("description"), p.doc);
  EXPECT_EQ(s.at(p.lo_open ? "exclusiveMinimum" : "minimum").get<double>(), p.lo);
  EXPECT_EQ(s.at("maximum").get<double>(), p.hi);
  EXPECT_NE(read_file(fs::path(STYLC_SOURCE_DIR) / "docs/style-format.md").find("| `" + name + "` |"), std::string::npos)
      << "docs/style-format.md's params table";
  EXPECT_NE(read_file(fs::path(STYLC_SOURCE_DIR) / "tests/fuzz/style.dict").find("\"" + name + ":\""), std::string::npos)
      << "the fuzz dictionary";
}

INSTANTIATE_TEST_SUITE_P(Params, EveryStage, testing::Range<size_t>(0, stylc::kParamCount),
                         [](const auto& info) { return std::string(stylc::kParamTable[info.param].name); });

TEST(Params, TheListsOutsideTheCompilerHoldNoOtherParam) {
  std::set<std::string> table;
  for (const stylc::ParamInfo& p : stylc::kParamTable) table.insert(p.name);
  std::set<std::string> generated, schema;
  for (const stylegen::ParamGrammar& g : stylegen::param_grammar()) generated.insert(g.name);
  EXPECT_EQ(generated, table) << "the style generator";
  const json doc = json::parse(read_file(fs::path(STYLC_SOURCE_DIR) / "docs/style-format.schema.json"));
  for (const auto& [key, value] : doc.at("properties").at("params").at("properties").items()) schema.insert(key);
  EXPECT_EQ(schema, table) << "the schema";
  for (const stylc::ir::OpInfo* o = stylc::ir::op_table_begin(); o != stylc::ir::op_table_end(); ++o)
    if (o->param) {
      EXPECT_TRUE(table.contains(o->param)) << "op " << o->name << " reads param " << o->param;
    }
}

TEST(Params, EveryPackerRejectsAParamTheTableDoesNotHave) {
  const std::string unknown = "no_such_param";
  stylrun::UniformValues u;
  EXPECT_NE(message_of([&] { u.param(unknown) = 1; }).find("unknown param 'no_such_param'"), std::string::npos);

  // A block whose param member names a param the table lacks: before the table, a two-way
  // choice gave it thickness_range's value.
  const stylc::CompileResult c = compile(style_setting("thickness_range", 2.375, "thickness"));
  ASSERT_TRUE(c.ok) << c.diagnostics_text;
  stylc::ResourcePlan plan = c.resources;
  for (stylc::UniformSemantic& s : plan.uniforms->semantics)
    if (s.kind == stylc::UniformSemantic::Kind::Param) s.param = unknown;
  EXPECT_NE(message_of([&] { stylrun::pack_uniforms(plan, u); }).find("unknown param 'no_such_param'"), std::string::npos);

  stylrun::FrameUniforms frame;
  frame.params[unknown] = 1;
  EXPECT_NE(message_of([&] { stylrun::reference_uniforms(c.style, frame); }).find("no_such_param"), std::string::npos);

  stylc::CompileResult renamed = c;
  json manifest = json::parse(c.manifest);
  for (json& m : manifest.at("uniforms").at("members"))
    if (m.at("semantic") == "param") m["param"] = unknown;
  renamed.manifest = manifest.dump();
  EXPECT_NE(message_of([&] { stylrun::plan_from(renamed); }).find("unknown param \"no_such_param\""), std::string::npos);

  const fs::path file = fs::path(testing::TempDir()) / "params-test-unknown.yaml";
  std::ofstream(file) << style_setting(unknown, 1, "thickness");
  std::string why;
  EXPECT_NE(message_of([&] { independent::StyleReference::load(file, {1, 0, 0, 0, 1, 0, 0, 0, 1}, why); })
                .find("params.no_such_param: a param the independent reference does not know"),
            std::string::npos);

  const stylc::CompileResult bad = compile(style_setting(unknown, 1, "thickness"));
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.diagnostics_text.find("unknown key 'no_such_param' in 'params'"), std::string::npos) << bad.diagnostics_text;
}

}  // namespace
