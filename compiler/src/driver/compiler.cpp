#include "stylc/compiler.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/spirv.h"
#include "emit/glsl_writer.h"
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

void decide_paths(const CompileOptions& o, CompileResult& r, Quality::AtlasFormat format) {
  const char* ext = o.target == Target::Spirv ? ".spv" : ".glsl";
  r.output_path = o.output_path.empty() ? fs::path(o.style_path).stem().string() + ext : o.output_path;
  fs::path base(r.output_path);
  const std::string e = base.extension().string();
  if (e == ".glsl" || e == ".spv" || e == ".frag") base.replace_extension();
  r.manifest_path = o.manifest_path.empty() ? base.string() + ".json" : o.manifest_path;
  r.atlas_path = o.atlas_path.empty() ? base.string() + ".atlas" + atlas_extension(format) : o.atlas_path;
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

bool run_pipeline(const CompileOptions& o, CompileResult& r) {
  Diagnostics& diags = r.diagnostics;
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
  if (o.quality.map_resolution) {
    q.map_resolution = *o.quality.map_resolution;
    for (Map& m : r.style.maps)
      if (!m.resolution_set && m.image.empty()) m.resolution = q.map_resolution;
  }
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
  r.requirements = analyze(r.module);
  // LIC needs passes of its own (neighbours of a computed image); until the pass partitioning
  // exists a smeared noise is refused, rather than silently rendered unsmeared.
  for (int n : r.requirements.noises) {
    const Noise& noise = r.style.noises[n];
    if (!noise.lic) continue;
    auto& d = diags.error(noise.lic->span, "line integral convolution ('lic' of noise '" + noise.name +
                                               "') is not supported by this version of stylc");
    Diagnostics::note(d, noise.span, "without 'lic' the noise is used unsmeared");
  }
  if (diags.has_errors()) return false;

  if (!r.requirements.maps.empty()) {
    std::vector<std::pair<int, const BakedMap*>> rows;
    for (int m : r.requirements.maps) rows.emplace_back(m, maps.baked(m));
    r.atlas = build_atlas(rows, q.atlas_format);
  }
  r.resources = plan_resources(r.style, r.requirements, r.atlas.has_value());

  TemplateLibrary templates;
  r.glsl = write_glsl(GlslInput{r.style, r.module, r.requirements, r.resources, r.atlas ? &*r.atlas : nullptr,
                                o.style_path, templates},
                      diags);
  if (diags.has_errors()) return false;

  std::string log;
  auto words = compile_glsl_fragment(r.glsl, log);
  if (!words) {
    internal_error(diags, "the generated GLSL does not compile", log);
    return false;
  }
  if (std::string bad = validate_spirv(*words); !bad.empty()) {
    internal_error(diags, "the generated SPIR-V does not validate", bad);
    return false;
  }
  if (o.optimize_spirv) {
    auto opt = optimize_spirv(*words, log);
    if (!opt) {
      internal_error(diags, "spirv-opt failed", log);
      return false;
    }
    if (std::string bad = validate_spirv(*opt); !bad.empty()) {
      internal_error(diags, "the optimized SPIR-V does not validate", bad);
      return false;
    }
    words = std::move(opt);
  }
  r.spirv = std::move(*words);

  r.dependencies.push_back(o.style_path);
  for (int m : r.requirements.maps)
    if (!r.style.maps[m].image.empty()) r.dependencies.push_back(r.style.maps[m].image_path);

  r.manifest = write_manifest(ManifestInput{r.style, r.requirements, r.resources, r.atlas ? &*r.atlas : nullptr,
                                            o.style_path, relative_to_manifest(r.output_path, r.manifest_path),
                                            o.target == Target::Spirv ? "spirv" : "glsl",
                                            r.atlas ? relative_to_manifest(r.atlas_path, r.manifest_path) : "",
                                            spirv_instruction_count(r.spirv)});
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
  try {
    r.ok = run_pipeline(options, r) && !r.diagnostics.has_errors();
  } catch (const std::exception& e) {
    internal_error(r.diagnostics, e.what(), "");
    r.ok = false;
  }
  r.diagnostics_text = r.source ? r.diagnostics.format(*r.source) : r.diagnostics.format(Source(options.style_path, ""));
  return r;
}

std::optional<std::vector<uint32_t>> compile_debug_view(const CompileResult& c, ir::NodeId node, std::string& error) {
  if (!c.ok || node >= c.module.nodes.size()) {
    error = "no such node";
    return std::nullopt;
  }
  TemplateLibrary templates;
  Diagnostics diags;
  GlslInput in{c.style, c.module, c.requirements, c.resources, c.atlas ? &*c.atlas : nullptr,
               c.source ? c.source->path() : "", templates, node};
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
  std::string out = make_escape(r.output_path) + " " + make_escape(r.manifest_path);
  if (r.atlas) out += " " + make_escape(r.atlas_path);
  out += ":";
  for (const auto& d : r.dependencies) out += " " + make_escape(d);
  out += "\n";
  return out;
}

}  // namespace stylc
