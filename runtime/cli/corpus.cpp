#include "corpus.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "stylc/output.h"
#include "stylrun/error.h"
#include "stylrun/image_io.h"
#include "stylrun/image_passes.h"
#include "stylrun/validation.h"

namespace stylrun::cli {
namespace fs = std::filesystem;
namespace {

constexpr int kFormat = 1;                    // entry.json's "stylc_corpus"
constexpr uint64_t kMaxPixels = 4096 * 4096;  // an entry's image, checked before its passes run
constexpr uintmax_t kMaxUniformBytes = 65536;

// The temporary folder an entry is written into; removed unless committed.
class EntryFolder {
 public:
  explicit EntryFolder(const fs::path& dir) : dir_(dir) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir, ec)))
      throw Error("--write-corpus " + dir.string() + ": it exists; an entry is written once (remove it first)");
    temp_ = dir.parent_path() / (dir.filename().string() + ".tmp." + std::to_string(getpid()));
    fs::remove_all(temp_, ec);
    if (!fs::create_directories(temp_, ec) || ec)
      throw Error("--write-corpus " + dir.string() + ": cannot make " + temp_.string() + ": " + ec.message());
  }
  ~EntryFolder() {
    std::error_code ec;
    if (!committed_) fs::remove_all(temp_, ec);
  }
  fs::path file(const std::string& name) const { return temp_ / name; }
  void commit() {
    std::error_code ec;
    fs::rename(temp_, dir_, ec);
    if (ec) throw Error("--write-corpus: cannot rename " + temp_.string() + " to " + dir_.string() + ": " + ec.message());
    committed_ = true;
  }

 private:
  fs::path dir_, temp_;
  bool committed_ = false;
};

FloatImage as_image(const std::vector<double>& v, int width, int height) {
  FloatImage img(static_cast<uint32_t>(width), static_cast<uint32_t>(height), 4);
  for (size_t i = 0; i < v.size() && i < img.pixels.size(); ++i) img.pixels[i] = static_cast<float>(v[i]);
  return img;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error("cannot write " + path.string());
}

// A file the entry names: a plain name inside its folder, nothing that leaves it.
fs::path entry_file(const fs::path& entry, const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key) || !j.at(key).is_string()) throw Error("entry.json: \"" + key + "\" (a file name) is missing");
  const std::string name = j.at(key).get<std::string>();
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos)
    throw Error("entry.json: \"" + key + "\" must name a file in the entry's folder, got \"" + name + "\"");
  return entry / name;
}

struct Row {
  std::string name, result = "FAIL", why;
  size_t passes = 0;
  ErrorStats stats;  // as --validate counts them (image_compare.h)
};

std::vector<double> as_doubles(const FloatImage& img) { return {img.pixels.begin(), img.pixels.end()}; }

void check_entry(const fs::path& entry, const Context& ctx, Row& row) {
  std::ifstream in(entry / "entry.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error("entry.json is not a JSON object");
  if (!j.contains("stylc_corpus") || j.at("stylc_corpus") != kFormat)
    throw Error("entry.json: \"stylc_corpus\" must be " + std::to_string(kFormat));
  if (!j.contains("tolerance") || !j.at("tolerance").is_number() || !(j.at("tolerance").get<double>() >= 0))
    throw Error("entry.json: \"tolerance\" (a number >= 0) is missing");
  const double tolerance = j.at("tolerance").get<double>();
  const StylePlan plan = load_plan(entry_file(entry, j, "manifest"));
  if (!j.contains("gbuffer") || !j.at("gbuffer").is_object()) throw Error("entry.json: \"gbuffer\" (channel: file) is missing");
  std::map<GBufferChannel, FloatImage> gbuffer;
  for (GBufferChannel ch : plan.gbuffer.list()) {
    const FloatImage img = read_image(entry_file(entry, j.at("gbuffer"), channel_name(ch)));
    if (static_cast<uint64_t>(img.width) * img.height > kMaxPixels)
      throw Error("G-buffer channel '" + std::string(channel_name(ch)) + "' is larger than 4096x4096");
    gbuffer.emplace(ch, img);
  }
  const fs::path uniforms = entry_file(entry, j, "uniforms");
  std::error_code ec;
  const uintmax_t size = fs::file_size(uniforms, ec);
  if (ec || size > kMaxUniformBytes) throw Error(uniforms.filename().string() + ": missing or larger than 64 KiB");
  std::vector<std::byte> bytes(size);
  std::ifstream ub(uniforms, std::ios::binary);
  if (!ub.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw Error("cannot read " + uniforms.filename().string());
  const FloatImage expected = read_image(entry_file(entry, j, "expected"));
  const FloatImage low = read_image(entry_file(entry, j, "expected_low"));
  const FloatImage high = read_image(entry_file(entry, j, "expected_high"));
  const auto it = gbuffer.find(GBufferChannel::normal);
  if (it == gbuffer.end()) throw Error("the style reads no normal: the entry has no coverage");
  const FloatImage& normal = it->second;
  if (low.width != normal.width || low.height != normal.height || low.channels != 4 || high.width != low.width ||
      high.height != low.height || high.channels != 4 || expected.width != low.width || expected.height != low.height ||
      expected.channels != 4)
    throw Error("the expected images are not RGBA at the G-buffer's size");

  ImagePasses passes(ctx, plan, gbuffer, bytes);
  row.passes = plan.passes.size();
  // --validate's rule: within the tolerance of expected.exr, or of the range [low, high] the
  // reference spans with its map lookups biased either way (validation.h's kStepBias).
  GBufferImages coverage;
  coverage.width = static_cast<int>(normal.width);
  coverage.height = static_cast<int>(normal.height);
  coverage.normal = normal.pixels;
  const std::vector<double> e = as_doubles(expected), lo = as_doubles(low), hi = as_doubles(high);
  row.stats = compare_images(passes.color().pixels, {&e, &lo, &hi}, 4, coverage, tolerance);
  row.result = row.stats.passes(tolerance) && row.stats.covered > 0 ? "pass" : "FAIL";
  if (row.stats.non_finite) row.why = "non-finite values";
  else if (row.stats.covered == 0) row.why = "no covered pixel";
}

}  // namespace

void write_corpus_entry(const fs::path& dir, const stylc::CompileResult& compiled, const StyleRenderer& renderer,
                        const FrameUniforms& frame, const std::string& rendered_on, double tolerance) {
  EntryFolder folder(dir);
  // The compiled passes under their own names: the manifest names its shaders and atlas by them.
  stylc::OutputSet artifacts;
  for (const stylc::PassArtifact& pass : compiled.passes) artifacts.add_text(folder.file(fs::path(pass.path).filename()), pass.file);
  if (compiled.atlas) artifacts.add_atlas(folder.file(fs::path(compiled.atlas_path).filename()), *compiled.atlas);
  const std::string manifest = fs::path(compiled.manifest_path).filename().string();
  artifacts.add_text(folder.file(manifest), compiled.manifest);
  std::string error;
  if (!artifacts.commit(error)) throw Error("--write-corpus: " + error);

  // The G-buffer as the GPU held it (normals already half floats), and what the reference
  // expects on it: every pixel between the lowest and the highest of the three evaluations.
  const GBufferImages g = read_gbuffer(renderer.gbuffer());
  nlohmann::json images = nlohmann::json::object();
  for (GBufferChannel ch : renderer.gbuffer().channels().list()) {
    const std::string name = std::string("gbuffer_") + channel_name(ch) + ".exr";
    write_exr(folder.file(name), renderer.gbuffer().read_back(ch));
    images[channel_name(ch)] = name;
  }
  const UniformValues u = reference_uniforms(compiled.style, frame);
  const ReferenceImage plain = evaluate_reference(compiled, g, u);
  const ReferenceImage below = evaluate_reference(compiled, g, u, {-kStepBias});
  const ReferenceImage above = evaluate_reference(compiled, g, u, {+kStepBias});
  std::vector<double> low = plain.color, high = plain.color;
  for (size_t i = 0; i < low.size(); ++i) {
    low[i] = std::min({plain.color[i], below.color[i], above.color[i]});
    high[i] = std::max({plain.color[i], below.color[i], above.color[i]});
  }
  // An entry must pass on the device that wrote it: a frame the reference does not trust here
  // (a parameter at a hard map step that the GPU's rounding puts a texel away) is no test of
  // another driver.
  const ErrorStats drawn = compare_images(renderer.color().pixels, {&plain.color, &below.color, &above.color}, 4, g, tolerance);
  if (drawn.covered == 0)
    throw Error("--write-corpus " + dir.string() + ": not written: the mesh covers no pixel of this view, so the entry would compare nothing");
  if (!drawn.passes(tolerance))
    throw Error("--write-corpus " + dir.string() + ": not written: on " + rendered_on + " itself " +
                std::to_string(drawn.over_tolerance + drawn.non_finite) +
                " pixels are beyond the tolerance of the reference (stylrun --validate says where)");
  write_exr(folder.file("expected.exr"), as_image(plain.color, g.width, g.height));
  write_exr(folder.file("expected_low.exr"), as_image(low, g.width, g.height));
  write_exr(folder.file("expected_high.exr"), as_image(high, g.width, g.height));
  const std::vector<std::byte>& block = renderer.uniform_bytes();
  write_text(folder.file("uniforms.bin"), std::string(reinterpret_cast<const char*>(block.data()), block.size()));

  const nlohmann::json entry{
      {"stylc_corpus", kFormat},
      {"style", compiled.style.name},
      {"manifest", manifest},
      {"size", {g.width, g.height}},
      {"gbuffer", images},
      {"uniforms", "uniforms.bin"},
      {"expected", "expected.exr"},
      {"expected_low", "expected_low.exr"},
      {"expected_high", "expected_high.exr"},
      {"tolerance", tolerance},
      {"coverage", "gbuffer normal alpha > 0.5; only covered pixels are compared"},
      {"rendered_on", rendered_on},
      {"stylc_version", STYLC_VERSION}};
  write_text(folder.file("entry.json"), entry.dump(2) + "\n");
  folder.commit();
}

bool check_corpus(const fs::path& dir, const Context& ctx, std::ostream& out) {
  std::vector<fs::path> entries;
  std::error_code ec;
  if (fs::exists(dir / "entry.json", ec)) entries.push_back(dir);
  else if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory() && fs::exists(e.path() / "entry.json")) entries.push_back(e.path());
  if (entries.empty()) throw Error("--check-corpus " + dir.string() + ": no entry (a folder with entry.json) there");
  std::sort(entries.begin(), entries.end());
  out << "conformance corpus " << dir.string() << ": " << entries.size() << " entries on " << ctx.driver_description() << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-40s %6s %8s %6s %10s  %s\n", "entry", "passes", "covered", "over", "max error", "result");
  out << line;
  size_t passed = 0;
  for (const fs::path& e : entries) {
    Row row;
    row.name = e.filename().string();
    try {
      check_entry(e, ctx, row);
    } catch (const std::exception& x) {
      row.result = "FAIL";
      row.why = x.what();
    }
    passed += row.result == "pass";
    std::snprintf(line, sizeof line, "%-40s %6zu %8zu %6zu %6.2f/255  %s", row.name.c_str(), row.passes, row.stats.covered,
                  row.stats.over_tolerance, row.stats.max_abs * 255, row.result.c_str());
    out << line << (row.why.empty() ? "" : " (" + row.why + ")") << "\n";
  }
  out << passed << " of " << entries.size() << " entries pass on " << ctx.driver_description() << "\n";
  return passed == entries.size();
}

}  // namespace stylrun::cli
