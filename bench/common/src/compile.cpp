#include "bench/compile.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "stylc/spirv.h"
#include "stylc/style.h"

namespace bench {

stylc::CompileResult compile_style(const std::string& path, const std::vector<std::string>& settings) {
  stylc::CompileOptions o;
  o.style_path = path;
  o.target = "spirv";
  o.output_path = "/nonexistent/bench.spv";  // compile() writes nothing; siblings are named after it
  o.quality.settings = settings;
  stylc::CompileResult r = stylc::compile(o);
  if (!r.ok) {
    std::string what = path;
    for (const auto& s : settings) what += " --quality " + s;
    throw std::runtime_error(what + " does not compile:\n" + r.diagnostics_text);
  }
  return r;
}

std::optional<std::string> rejected_setting(const std::string& setting) {
  stylc::Quality q;
  std::string error;
  if (stylc::apply_quality_setting(setting, q, error)) return std::nullopt;
  return error.empty() ? "rejected" : error;
}

bool same_artifacts(const stylc::CompileResult& a, const stylc::CompileResult& b) {
  if (a.passes.size() != b.passes.size()) return false;
  for (size_t i = 0; i < a.passes.size(); ++i)
    if (a.passes[i].spirv != b.passes[i].spirv) return false;
  if (a.atlas.has_value() != b.atlas.has_value()) return false;
  if (!a.atlas) return true;
  return a.atlas->format == b.atlas->format && a.atlas->width == b.atlas->width && a.atlas->height == b.atlas->height &&
         a.atlas->pixels == b.atlas->pixels;
}

size_t spirv_instructions(const stylc::CompileResult& compiled) {
  size_t n = 0;
  for (const auto& p : compiled.passes) n += stylc::spirv_instruction_count(p.spirv);
  return n;
}

std::string source_dir() { return STYLC_SOURCE_DIR; }

std::string style_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::vector<std::string> example_styles(const std::string& filter) {
  std::vector<std::string> words;
  std::stringstream ss(filter);
  for (std::string w; std::getline(ss, w, ',');)
    if (!w.empty()) words.push_back(w);
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(source_dir() + "/styles")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string stem = e.path().stem().string();
    const bool keep = words.empty() || std::any_of(words.begin(), words.end(), [&](const std::string& w) {
                        return stem.find(w) != std::string::npos;
                      });
    if (keep) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace bench
