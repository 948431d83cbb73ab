#include "stylc/compiler.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/requirements.h"
#include "backend/target.h"
#include "bake/atlas.h"
#include "diag/utf8.h"
#include "emit/glsl_writer.h"
#include "emit/pass_writer.h"
#include "lower/lower.h"
#include "manifest/manifest_writer.h"
#include "passes/forward_inputs.h"
#include "passes/partition.h"
#include "passes/pass_graph.h"
#include "reader/yaml_reader.h"
#include "resolve/resolver.h"
#include "stylc/spirv.h"
#include "transforms/transform.h"

namespace stylc {
namespace fs = std::filesystem;

const char* version() { return STYLC_VERSION; }

std::vector<std::pair<std::string, std::string>> targets() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Backend* b : backends()) out.emplace_back(b->name(), b->extension());
  return out;
}

std::string target_extension(const std::string& target) {
  const Backend* b = find_backend(target);
  return b ? std::string(b->extension()) : std::string();
}

bool target_takes_material_only(const std::string& name) {
  const Backend* b = find_backend(name);
  return b && b->material_only();
}

std::vector<std::string> target_names() {
  std::vector<std::string> out;
  for (const auto& [name, extension] : targets()) out.push_back(name);
  return out;
}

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
// A target's extension may have two dots (".es.frag"): the longest one the name ends with goes.
std::string pass_base(const std::string& output) {
  const std::string name = fs::path(output).filename().string();
  size_t strip = 0;
  const auto ends_with = [&](std::string_view e) {
    return name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".frag")) strip = 5;
  for (const Backend* b : backends())
    if (ends_with(b->extension())) strip = std::max(strip, b->extension().size());
  return output.substr(0, output.size() - strip);
}

void decide_paths(const CompileOptions& o, const Backend& target, CompileResult& r, Quality::AtlasFormat format) {
  r.output_path = o.output_path.empty() ? fs::path(o.style_path).stem().string() + std::string(target.extension())
                                        : o.output_path;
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

// The manifest is JSON, which holds Unicode text, and a Linux file name is bytes: a name it would
// record that is not UTF-8 is an error naming the file (the JSON writer would throw).
bool names_fit_json(const ManifestInput& m, const CompileResult& r, Diagnostics& diags) {
  const auto check = [&](const std::string& recorded, const char* what, const std::string& path) {
    const size_t bad = first_invalid_utf8(recorded);
    if (bad == std::string::npos) return true;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(recorded[bad]));
    diags.error(Span{}, std::string(what) + " '" + printable_name(path) + "' is not UTF-8 (byte " + hex +
                            "): the manifest, which is JSON, cannot record it; rename the file");
    return false;
  };
  bool ok =
      check(m.source, "the style file's name", m.source) && check(m.source_file, "the style file's name", m.source);
  for (const PassArtifact& p : r.passes) ok = ok && check(p.shader_file, "the output's name", p.path);
  return ok && check(m.atlas_file, "the atlas's name", r.atlas_path);
}

// The overrides as KEY=VALUE settings, applied in the order run_pipeline applies them.
std::vector<std::string> override_settings(const QualityOverrides& q) {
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
  // The files this compile reads, known as they are read, so even a style with errors names them
  // (no output of a --out-dir run may replace one): the style, then its images.
  r.dependencies.push_back(o.style_path);
  r.dependency_spans.push_back(Span{});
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
  const Backend* found = find_backend(o.target);
  if (!found) {
    diags.error(Span{}, "unknown target '" + o.target + "'");
    return false;
  }
  const Backend& target = *found;
  if (target.material_only() && o.mode != ShadingMode::Forward) {
    diags.error(Span{}, "target '" + o.target + "' takes only a forward material (--mode forward): it draws no G-buffer");
    return false;
  }
  std::vector<std::pair<std::string, Span>> images;
  auto style = resolve_style(*r.source, *root, fs::path(o.style_path).stem().string(), diags, &images);
  for (auto& [path, span] : images) {
    r.dependencies.push_back(std::move(path));
    r.dependency_spans.push_back(span);
  }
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
  decide_paths(o, target, r, q.atlas_format);
  // The atlas's file format follows its quality.atlas_format; another extension would mislead.
  if (!o.atlas_path.empty() && fs::path(o.atlas_path).extension() != atlas_extension(q.atlas_format)) {
    diags.error(Span{}, "--atlas " + o.atlas_path + ": this style's atlas is " + atlas_format_name(q.atlas_format) +
                            ", written as " + atlas_extension(q.atlas_format));
    return false;
  }

  // Lowering hands everything the back half needs to the module; from here on only the module
  // is read.
  ir::Module lowered = lower(r.style);
  if (std::string bad = ir::verify(lowered); !bad.empty()) {
    internal_error(diags, "invalid IR after lowering", bad);
    return false;
  }
  MapTable maps(lowered, diags);
  TransformContext ctx{maps};
  r.module = optimize(lowered, ctx);
  if (diags.has_errors()) return false;
  if (std::string bad = ir::verify(r.module); !bad.empty()) {
    internal_error(diags, "invalid IR after optimization", bad);
    return false;
  }
  r.ir_text = ir::print(r.module);
  ir::Module& m = r.module;
  m.passes = partition(m, analyze(m), diags);
  if (diags.has_errors()) return false;
  if (o.mode == ShadingMode::Forward) {
    check_forward(m, target.material_only() ? "--target " + std::string(target.name()) : "--mode forward", diags);
    if (diags.has_errors()) return false;
  }
  if (o.mode == ShadingMode::Forward && (!o.prepasses || target.material_only())) {
    check_without_prepasses(m, o.prepasses ? "--target " + std::string(target.name()) : "--no-prepass", diags);
    if (diags.has_errors()) return false;
  }
  const PassRequirements needs = pass_requirements(m, o.mode);
  r.requirements = needs.all;

  t.front_end = ms_since(start);
  if (!r.requirements.maps.empty()) {
    std::vector<std::pair<int, const BakedMap*>> rows;
    bool baked_all = true;
    for (int i : r.requirements.maps) {
      const BakedMap* baked = maps.baked(i);
      baked_all = baked_all && baked;  // each failure is reported by the baker
      rows.emplace_back(i, baked);
    }
    if (!baked_all) return false;
    r.atlas = build_atlas(rows, m.quality.atlas_format);
  }
  const Atlas* atlas = r.atlas ? &*r.atlas : nullptr;
  t.bake = ms_since(start);

  // The pass graph, walked: each pass written as GLSL 450, then checked and compiled, then
  // turned into the target's file.
  TemplateLibrary templates;
  const std::string base = pass_base(r.output_path) + ".";
  std::vector<PassArtifact> passes = plan_passes(m, needs, atlas != nullptr, o.mode);
  for (PassArtifact& pass : passes) {
    pass.glsl = write_pass_glsl(pass, m, needs, atlas, o.style_path, templates, diags);
    if (diags.has_errors()) return false;
    pass.path = is_style_pass(pass) ? r.output_path : base + pass.name + std::string(target.extension());
    pass.shader_file = relative_to_manifest(pass.path, r.manifest_path);
  }
  r.passes = std::move(passes);  // written, each one
  r.resources = r.passes.back().resources;
  r.glsl = r.passes.back().glsl;
  t.emit = ms_since(start);
  // With stop_after_glsl the back end is skipped, and the manifest is still written (it holds
  // the style's names, which the front-end fuzzer must reach).
  for (size_t i = 0; i < (o.stop_after_glsl ? 0 : r.passes.size()); ++i) {
    PassArtifact& pass = r.passes[i];
    auto words = compile_pass(pass.glsl, o.optimize_spirv, diags, t);
    if (!words) return false;
    pass.spirv = std::move(*words);
    std::string error;
    if (!target.emit(pass, o.target_options, pass.file, error)) {
      internal_error(diags, "target " + std::string(target.name()) + " cannot write pass " + pass.name, error);
      return false;
    }
  }
  if (!o.stop_after_glsl) r.spirv = r.passes.back().spirv;
  start = Clock::now();

  ManifestInput manifest{m, target, r.requirements, r.resources, atlas, o.style_path,
                         relative_to_manifest(o.style_path, r.manifest_path),
                         r.atlas ? relative_to_manifest(r.atlas_path, r.manifest_path) : "", r.passes,
                         override_settings(o.quality), target.profile(o.target_options), o.mode};
  if (!names_fit_json(manifest, r, diags)) return false;
  r.manifest = write_manifest(manifest);
  t.manifest = ms_since(start);
  return true;
}

// Make and Ninja (1.11, src/depfile_parser.in.cc) both read "\\ " as a space, "\\#" as '#', "$$"
// as '$' and "\\:" as ':'. Nothing else can be escaped for both: Ninja ends a name at any other
// byte outside [A-Za-z0-9+,/_:.~()}{%=@[]!-] and 0x80-0xFF and keeps the backslashes Make
// removes; Make reads '=' as a variable, ';' as a recipe, '|' as order-only prerequisites, '['
// as a glob, "~user" as a home folder, "lib(member)" as an archive member and '%' in a target
// as a pattern, and "\\ " at the end of a line as a line continuation.
// Returns what in `name` neither may misread, or "" when depfile_escape() makes it safe.
std::string depfile_problem(const std::string& name, bool target) {
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7F) {
      static const char* const kNames[] = {"a newline", "a carriage return", "a tab"};
      char code[16];
      std::snprintf(code, sizeof code, " (U+%04X)", c);
      const char* what = c == '\n' ? kNames[0] : c == '\r' ? kNames[1] : c == '\t' ? kNames[2] : "a control character";
      return what + std::string(code);
    }
    if (std::string_view("\"&'*;<>?\\^`|=[").find(static_cast<char>(c)) != std::string_view::npos ||
        (target && c == '%'))
      return std::string("'") + static_cast<char>(c) + "'";
  }
  if (name.empty()) return "";
  if (name.front() == '~') return "a leading '~' (Make reads a home folder)";
  if (name.back() == ':') return "a final ':'";
  if (name.back() == ' ') return "a final space";
  if (name.back() == ')' && name.find('(') != std::string::npos)
    return "a final ')' (Make reads \"lib(member)\" as an archive member)";
  return "";
}

std::string depfile_escape(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c == ' ' || c == '#' || c == ':') out += '\\';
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
  GlslInput in{c.module, style_pass, c.resources, c.atlas ? &*c.atlas : nullptr, c.source ? c.source->path() : "",
               templates, node};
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

std::optional<std::string> make_depfile(const CompileResult& r, const std::string& target, Diagnostics& diags) {
  const auto name = [&](const std::string& n, bool is_target, Span span, const std::string& what) {
    if (const std::string problem = depfile_problem(n, is_target); !problem.empty())
      diags.error(span, what + " '" + printable_name(n) +
                            "' cannot be written in a depfile (-MD) so that Make and Ninja read it back: it has " +
                            problem);
    return depfile_escape(n);
  };
  std::string out;
  if (!target.empty()) {
    out = name(target, true, Span{}, "-MT target");
  } else {
    for (const PassArtifact& p : r.passes) out += name(p.path, true, Span{}, "output") + " ";
    out += name(r.manifest_path, true, Span{}, "manifest");
    if (r.atlas) out += " " + name(r.atlas_path, true, Span{}, "atlas");
  }
  out += ":";
  for (size_t i = 0; i < r.dependencies.size(); ++i) {
    const Span span = r.dependency_spans[i];
    out += " " + name(r.dependencies[i], false, span, span.valid() ? "image" : "style file");
  }
  out += "\n";
  if (diags.has_errors()) return std::nullopt;
  return out;
}

}  // namespace stylc
