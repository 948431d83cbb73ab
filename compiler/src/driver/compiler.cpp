#include "stylc/compiler.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/spirv.h"
#include "emit/glsl_writer.h"
#include "emit/lic_writer.h"
#include "lower/lower.h"
#include "manifest/manifest_writer.h"
#include "reader/yaml_reader.h"
#include "resolve/resolver.h"
#include "transforms/transform.h"

namespace stylc {
namespace fs = std::filesystem;

const char* version() { return STYLC_VERSION; }

namespace {

std::optional<std::string> read_style_file(const std::string& path, Diagnostics& diags) {
  std::error_code ec;
  auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    diags.error(Span{}, "cannot read style file: no such file");
    return std::nullopt;
  }
  if (!fs::is_regular_file(status)) {
    diags.error(Span{}, "cannot read style file: not a regular file");
    return std::nullopt;
  }
  auto size = fs::file_size(path, ec);
  if (ec || size > kMaxStyleBytes) {
    diags.error(Span{}, "style file too large: " + std::to_string(size) + " bytes (at most " +
                            std::to_string(kMaxStyleBytes) + ")");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    diags.error(Span{}, "cannot read style file");
    return std::nullopt;
  }
  return text.str();
}

// OUT.glsl -> OUT: the stem every sibling file is named after (OUT.json, OUT.pre.glsl, ...).
std::string pass_base(const std::string& output) {
  fs::path p(output);
  const std::string e = p.extension().string();
  if (e == ".glsl" || e == ".spv" || e == ".frag") p.replace_extension();
  return p.string();
}

void decide_paths(const CompileOptions& o, CompileResult& r, Quality::AtlasFormat format) {
  const char* ext = o.target == Target::Spirv ? ".spv" : ".glsl";
  r.output_path = o.output_path.empty() ? fs::path(o.style_path).stem().string() + ext : o.output_path;
  const std::string base = pass_base(r.output_path);
  r.manifest_path = o.manifest_path.empty() ? base + ".json" : o.manifest_path;
  r.atlas_path = o.atlas_path.empty() ? base + ".atlas" + atlas_extension(format) : o.atlas_path;
}

// A path as the manifest should name it: relative to the manifest's own folder.
std::string relative_to_manifest(const std::string& file, const std::string& manifest) {
  fs::path dir = fs::absolute(manifest).lexically_normal().parent_path();
  return fs::absolute(file).lexically_normal().lexically_relative(dir).generic_string();
}

void internal_error(Diagnostics& diags, const std::string& what, const std::string& log) {
  auto& d = diags.error(Span{}, "internal compiler error: " + what);
  std::istringstream lines(log);
  std::string line;
  for (int i = 0; i < 20 && std::getline(lines, line);)
    if (!line.empty()) {
      Diagnostics::note(d, Span{}, line);
      ++i;
    }
  Diagnostics::note(d, Span{}, "this is a bug in stylc; please report it with the style file");
}

// GLSL to validated (and with -O optimized) SPIR-V; a failure here is a stylc bug.
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point& start) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  return ms;
}

std::optional<std::vector<uint32_t>> compile_pass(const std::string& glsl, bool optimize, Diagnostics& diags,
                                                  StageTimings& t) {
  std::string log;
  Clock::time_point start = Clock::now();
  auto words = compile_glsl_fragment(glsl, log);
  t.glslang += ms_since(start);
  struct Charge {  // SPIRV-Tools time, on every way out
    Clock::time_point& start;
    StageTimings& t;
    ~Charge() { t.spirv_tools += ms_since(start); }
  } charge{start, t};
  if (!words) {
    internal_error(diags, "the generated GLSL does not compile", log);
    return std::nullopt;
  }
  if (std::string bad = validate_spirv(*words); !bad.empty()) {
    internal_error(diags, "the generated SPIR-V does not validate", bad);
    return std::nullopt;
  }
  if (!optimize) return words;
  auto opt = optimize_spirv(*words, log);
  if (!opt) {
    internal_error(diags, "spirv-opt failed", log);
    return std::nullopt;
  }
  if (std::string bad = validate_spirv(*opt); !bad.empty()) {
    internal_error(diags, "the optimized SPIR-V does not validate", bad);
    return std::nullopt;
  }
  return opt;
}


// What the LIC pre-pass evaluates: the guides, and the smeared noises at the model-space position.
Requirements prepass_requirements(const CompileResult& r) {
  std::vector<ir::NodeId> guides;
  for (const PrepassChannel& c : r.layout.channels)
    if (c.kind == PrepassChannel::Kind::Node) guides.push_back(c.node);
  Requirements prepass = analyze_nodes(r.module, guides);
  for (const LicPass& l : r.layout.lics) {
    prepass.gbuffer.insert(GBuffer::Position);
    prepass.noises.push_back(l.noise);
  }
  return prepass;
}

// What the field and LIC passes read besides the pre-pass: coverage, depth (streaks stop at
// jumps), and tangents for tangent fields.
Requirements lic_pass_requirements(const CompileResult& r) {
  Requirements lic;
  for (const LicPass& l : r.layout.lics) {
    lic.gbuffer.insert(GBuffer::Depth);
    if (r.style.noises[l.noise].lic->field == Lic::Field::Tangent) lic.gbuffer.insert(GBuffer::Tangent);
  }
  return lic;
}

// The pre-pass, the field passes (lic_field: half) and one pass per LIC, ahead of the style pass
// (passes/partition.h).
void add_lic_passes(const CompileOptions& o, CompileResult& r, const Requirements& prepass, const Atlas* atlas,
                    const TemplateLibrary& templates, const std::string& base, const std::string& ext, Diagnostics& diags) {
  PassArtifact pre{"pre", "prepass", "", {}, plan_resources(r.style, r.requirements, prepass, atlas != nullptr), {},
                   base + "pre" + ext};
  for (int a = 0; a < r.layout.attachments(); ++a) pre.outputs.push_back("pre" + std::to_string(a));
  GlslInput in{r.style, r.module, prepass, pre.resources, atlas, o.style_path, templates};
  in.passes = &r.layout;
  in.prepass = true;
  pre.glsl = write_glsl(in, diags);
  r.passes.push_back(std::move(pre));
  for (size_t i = 0; i < r.layout.fields.size(); ++i) {
    const FieldPass& f = r.layout.fields[i];
    const std::string name = "field" + std::to_string(i);
    PassArtifact field{name, "field", "", {}, plan_field_resources(f.guide_channel >= 0 ? f.guide_channel / 4 : -1),
                       {name}, base + name + ext, true};
    field.glsl = write_field_glsl(FieldInput{r.style, f, field.resources, o.style_path, templates});
    r.passes.push_back(std::move(field));
  }
  for (size_t i = 0; i < r.layout.lics.size(); ++i) {
    const LicPass& l = r.layout.lics[i];
    const std::string name = "lic" + std::to_string(i);
    PassArtifact lic{name, "lic", "", {},
                     plan_lic_resources(l.noise_channel / 4, l.guide_channel >= 0 ? l.guide_channel / 4 : -1,
                                        r.style.noises[l.noise].lic->field == Lic::Field::Tangent, l.field),
                     {name}, base + name + ext};
    lic.glsl = write_lic_glsl(LicInput{r.style, l, lic.resources, o.style_path, templates});
    r.passes.push_back(std::move(lic));
  }
}

// The overrides as KEY=VALUE settings, applied in the order run_pipeline applies them.
std::vector<std::string> quality_settings(const QualityOverrides& q) {
  std::vector<std::string> out;
  if (q.atlas_format) {
    static const char* const kNames[] = {"unorm8", "unorm16", "float32"};
    out.push_back(std::string("atlas_format=") + kNames[static_cast<int>(*q.atlas_format)]);
  }
  if (q.map_resolution) out.push_back("map_resolution=" + std::to_string(*q.map_resolution));
  out.insert(out.end(), q.settings.begin(), q.settings.end());
  return out;
}

bool run_pipeline(const CompileOptions& o, CompileResult& r) {
  Diagnostics& diags = r.diagnostics;
  StageTimings& t = r.timings;
  Clock::time_point start = Clock::now();
  std::optional<std::string> text = o.style_text;
  if (!text) text = read_style_file(o.style_path, diags);
  if (!text) return false;
  r.source.emplace(o.style_path, std::move(*text));
  if (r.source->text().size() > kMaxStyleBytes) {
    diags.error(Span{}, "style too large: at most " + std::to_string(kMaxStyleBytes) + " bytes");
    return false;
  }
  auto root = read_yaml(*r.source, diags);
  if (!root) return false;
  auto style = resolve_style(*r.source, *root, fs::path(o.style_path).stem().string(), diags);
  if (!style) return false;
  r.style = std::move(*style);
  Quality& q = r.style.quality;
  if (o.quality.atlas_format) q.atlas_format = *o.quality.atlas_format;
  if (o.quality.map_resolution) q.map_resolution = *o.quality.map_resolution;
  for (const std::string& setting : o.quality.settings) {
    std::string error;
    if (!apply_quality_setting(setting, q, error)) {
      diags.error(Span{}, error);
      return false;
    }
  }
  for (Map& m : r.style.maps)
    if (!m.resolution_set && m.image.empty()) m.resolution = q.map_resolution;
  decide_paths(o, r, q.atlas_format);

  MapTable maps(r.style, diags);
  TransformContext ctx{r.style, maps};
  r.module = optimize(lower(r.style), ctx);
  if (diags.has_errors()) return false;
  if (std::string bad = ir::verify(r.module, r.style); !bad.empty()) {
    internal_error(diags, "invalid IR after optimization", bad);
    return false;
  }
  r.ir_text = ir::print(r.module, r.style);
  const Requirements style_pass = analyze(r.module);
  r.layout = partition(r.module, r.style, style_pass, diags);
  if (diags.has_errors()) return false;

  const Requirements prepass = prepass_requirements(r);
  const Requirements lic_inputs = lic_pass_requirements(r);
  r.requirements = r.layout.has_lic() ? merge(merge(style_pass, prepass), lic_inputs) : style_pass;

  t.front_end = ms_since(start);
  if (!r.requirements.maps.empty()) {
    std::vector<std::pair<int, const BakedMap*>> rows;
    for (int m : r.requirements.maps) rows.emplace_back(m, maps.baked(m));
    r.atlas = build_atlas(rows, q.atlas_format);
  }
  const Atlas* atlas = r.atlas ? &*r.atlas : nullptr;
  t.bake = ms_since(start);
  TemplateLibrary templates;
  const std::string base = pass_base(r.output_path);
  const std::string ext = o.target == Target::Spirv ? ".spv" : ".glsl";

  if (r.layout.has_lic()) add_lic_passes(o, r, prepass, atlas, templates, base + ".", ext, diags);
  r.resources = plan_resources(r.style, r.requirements, style_pass, atlas != nullptr, static_cast<int>(r.layout.lics.size()));
  GlslInput in{r.style, r.module, style_pass, r.resources, atlas, o.style_path, templates};
  in.passes = &r.layout;
  r.glsl = write_glsl(in, diags);
  if (diags.has_errors()) return false;
  r.passes.push_back(PassArtifact{"style", "style", r.glsl, {}, r.resources, {"color"}, r.output_path});
  t.emit = ms_since(start);

  for (PassArtifact& pass : r.passes) {
    auto words = compile_pass(pass.glsl, o.optimize_spirv, diags, t);
    if (!words) return false;
    pass.spirv = std::move(*words);
  }
  r.spirv = r.passes.back().spirv;
  start = Clock::now();

  r.dependencies.push_back(o.style_path);
  for (int m : r.requirements.maps)
    if (!r.style.maps[m].image.empty()) r.dependencies.push_back(r.style.maps[m].image_path);

  ManifestInput manifest{r.style, r.requirements, r.resources, atlas, o.style_path,
                         o.target == Target::Spirv ? "spirv" : "glsl",
                         r.atlas ? relative_to_manifest(r.atlas_path, r.manifest_path) : "", {},
                         quality_settings(o.quality)};
  for (const PassArtifact& p : r.passes) {
    ManifestPass mp{p.name, p.kind, relative_to_manifest(p.path, r.manifest_path), &p.resources, {},
                    spirv_instruction_count(p.spirv), p.half_resolution};
    for (const std::string& name : p.outputs) mp.outputs.emplace_back(name, p.kind == "style" ? "rgba8_unorm" : "rgba32f");
    manifest.passes.push_back(std::move(mp));
  }
  r.manifest = write_manifest(manifest);
  t.manifest = ms_since(start);
  return true;
}

std::string make_escape(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#' || c == '\\') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

CompileResult compile(const CompileOptions& options) {
  CompileResult r;
  const Clock::time_point start = Clock::now();
  try {
    r.ok = run_pipeline(options, r) && !r.diagnostics.has_errors();
  } catch (const std::exception& e) {
    internal_error(r.diagnostics, e.what(), "");
    r.ok = false;
  }
  r.diagnostics_text = r.source ? r.diagnostics.format(*r.source) : r.diagnostics.format(Source(options.style_path, ""));
  r.timings.total = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return r;
}

std::optional<std::vector<uint32_t>> compile_debug_view(const CompileResult& c, ir::NodeId node, std::string& error) {
  if (!c.ok || node >= c.module.nodes.size()) {
    error = "no such node";
    return std::nullopt;
  }
  TemplateLibrary templates;
  Diagnostics diags;
  // The style pass's view of the module: its inputs, and the LIC results it reads as images.
  const Requirements style_pass = analyze(c.module);
  GlslInput in{c.style, c.module, style_pass, c.resources, c.atlas ? &*c.atlas : nullptr,
               c.source ? c.source->path() : "", templates, node};
  in.passes = &c.layout;
  std::string glsl;
  try {
    glsl = write_glsl(in, diags);
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
  if (diags.has_errors()) {
    error = diags.format_plain("stylc");
    return std::nullopt;
  }
  auto words = compile_glsl_fragment(glsl, error);
  if (!words) return std::nullopt;
  if (std::string bad = validate_spirv(*words); !bad.empty()) {
    error = bad;
    return std::nullopt;
  }
  return words;
}

std::string make_depfile(const CompileResult& r) {
  std::string out;
  for (const PassArtifact& p : r.passes) out += make_escape(p.path) + " ";
  out += make_escape(r.manifest_path);
  if (r.atlas) out += " " + make_escape(r.atlas_path);
  out += ":";
  for (const auto& d : r.dependencies) out += " " + make_escape(d);
  out += "\n";
  return out;
}

}  // namespace stylc
