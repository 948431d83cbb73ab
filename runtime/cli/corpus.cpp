#include "corpus.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "stylc/output.h"
#include "stylrun/error.h"
#include "stylrun/image_io.h"
#include "stylrun/image_passes.h"
#include "stylrun/validation.h"

namespace stylrun::cli {
namespace fs = std::filesystem;
namespace {

constexpr int kFormat = 2;                    // entry.json's "stylc_corpus" (2: with "checksums")
constexpr uint64_t kMaxPixels = 4096 * 4096;  // an entry's image, checked before its passes run
constexpr uintmax_t kMaxUniformBytes = 65536;
constexpr uintmax_t kMaxEntryJsonBytes = uintmax_t{1} << 20;
constexpr uintmax_t kMaxEntryFileBytes = uintmax_t{1} << 30;  // a 4096x4096 RGBA32F EXR is 256 MiB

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

// A file of the entry, refused unless it is a regular file of at most `max_bytes`: opened without
// blocking (a FIFO's open waits for a writer) and checked on the open descriptor, so that nothing
// can swap the file between the check and the read. fn(bytes, count) gets it in pieces.
template <typename Fn>
void read_regular(const fs::path& path, uintmax_t max_bytes, Fn&& fn) {
  const std::string name = path.filename().string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(name + ": cannot open: " + std::strerror(errno));
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st{};
  if (::fstat(fd, &st) != 0) throw Error(name + ": cannot stat: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw Error(name + ": not a regular file");
  if (static_cast<uintmax_t>(st.st_size) > max_bytes) throw Error(name + ": larger than " + std::to_string(max_bytes >> 10) + " KiB");
  std::vector<char> buffer(std::min<size_t>(static_cast<size_t>(st.st_size), size_t{1} << 20) + 1);
  uintmax_t total = 0;
  while (true) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(name + ": cannot read: " + std::strerror(errno));
    if (n == 0) return;
    total += static_cast<uintmax_t>(n);
    if (total > max_bytes) throw Error(name + ": it grew past " + std::to_string(max_bytes >> 10) + " KiB while read");
    fn(buffer.data(), static_cast<size_t>(n));
  }
}

std::string read_regular(const fs::path& path, uintmax_t max_bytes) {
  std::string bytes;
  read_regular(path, max_bytes, [&](const char* data, size_t n) { bytes.append(data, n); });
  return bytes;
}

std::string crc_of(const fs::path& path) {
  uLong crc = crc32(0, nullptr, 0);
  read_regular(path, kMaxEntryFileBytes, [&](const char* data, size_t n) {
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), static_cast<uInt>(n));
  });
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
  return hex;
}

// Every file of the entry but entry.json, by name, with its CRC-32: what binds the expected
// images to the passes, G-buffer and uniforms they were computed from.
nlohmann::json checksums_of(const fs::path& folder) {
  nlohmann::json sums = nlohmann::json::object();
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name != "entry.json") sums[name] = crc_of(e.path());
  }
  return sums;
}

// The entry's folder holds exactly the files entry.json's "checksums" lists, each unchanged: an
// expected image copied from another entry, or a shader edited since, would be checked against
// images it did not make.
void check_checksums(const fs::path& entry, const nlohmann::json& j) {
  if (!j.contains("checksums") || !j.at("checksums").is_object())
    throw Error("entry.json: \"checksums\" (file: CRC-32) is missing");
  const nlohmann::json& recorded = j.at("checksums");
  const nlohmann::json found = checksums_of(entry);
  for (const auto& [name, crc] : recorded.items())
    if (!found.contains(name)) throw Error("entry.json: \"checksums\" lists " + name + ", which the entry's folder lacks");
  for (const auto& [name, crc] : found.items()) {
    if (!recorded.contains(name))
      throw Error(name + ": not in entry.json's \"checksums\": the entry was not written with it");
    if (recorded.at(name) != crc)
      throw Error(name + ": its CRC-32 is " + crc.get<std::string>() + ", entry.json's \"checksums\" records " +
                  recorded.at(name).dump() + ": not the file this entry was written with");
  }
}

struct Row {
  std::string name, result = "FAIL", why;
  size_t passes = 0;
  ErrorStats stats;  // as --validate counts them (image_compare.h)
};

std::vector<double> as_doubles(const FloatImage& img) { return {img.pixels.begin(), img.pixels.end()}; }

void check_entry(const fs::path& entry, const Context& ctx, Row& row) {
  const nlohmann::json j = nlohmann::json::parse(read_regular(entry / "entry.json", kMaxEntryJsonBytes), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error("entry.json is not a JSON object");
  if (!j.contains("stylc_corpus") || j.at("stylc_corpus") != kFormat)
    throw Error("entry.json: \"stylc_corpus\" must be " + std::to_string(kFormat));
  // A tolerance of 1 passes any image: the entry would test nothing.
  if (!j.contains("tolerance") || !j.at("tolerance").is_number() || !(j.at("tolerance").get<double>() >= 0) ||
      !(j.at("tolerance").get<double>() <= kMaxCorpusTolerance))
    throw Error("entry.json: \"tolerance\" must be a number from 0 to " + std::to_string(kMaxCorpusTolerance) + " (16/255)" +
                (j.contains("tolerance") ? ", got " + j.at("tolerance").dump() : ""));
  const double tolerance = j.at("tolerance").get<double>();
  check_checksums(entry, j);
  const StylePlan plan = load_plan(entry_file(entry, j, "manifest"));
  if (!j.contains("style") || j.at("style") != plan.name)
    throw Error("entry.json: \"style\" is " + (j.contains("style") ? j.at("style").dump() : std::string("missing")) +
                ", but its manifest is of style \"" + plan.name + "\"");
  if (!j.contains("gbuffer") || !j.at("gbuffer").is_object()) throw Error("entry.json: \"gbuffer\" (channel: file) is missing");
  std::map<GBufferChannel, FloatImage> gbuffer;
  for (GBufferChannel ch : plan.gbuffer.list()) {
    const FloatImage img = read_image(entry_file(entry, j.at("gbuffer"), channel_name(ch)));
    if (static_cast<uint64_t>(img.width) * img.height > kMaxPixels)
      throw Error("G-buffer channel '" + std::string(channel_name(ch)) + "' is larger than 4096x4096");
    gbuffer.emplace(ch, img);
  }
  const std::string block = read_regular(entry_file(entry, j, "uniforms"), kMaxUniformBytes);
  std::vector<std::byte> bytes(block.size());
  std::memcpy(bytes.data(), block.data(), block.size());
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
  if (j.value("size", nlohmann::json()) != nlohmann::json::array({normal.width, normal.height}))
    throw Error("entry.json: \"size\" is " + j.value("size", nlohmann::json()).dump() + ", but its G-buffer is " +
                std::to_string(normal.width) + "x" + std::to_string(normal.height));

  ImagePasses passes(ctx, plan, gbuffer, bytes);
  row.passes = plan.passes.size();
  // --validate's rule: within the tolerance of expected.exr, or of the bounds [low, high] the
  // reference gives with kStepBias allowed at every lookup (validation.h).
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
  // An entry replays the style pass on the G-buffer it stores; it has no place for a shadow map yet.
  if (!compiled.requirements.shadows.empty())
    throw Error("--write-corpus: style '" + compiled.module.name +
                "' reads shadow(L), whose shadow map a corpus entry does not hold yet (docs/conformance.md)");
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
  // expects on it: every pixel within the bounds of its value with kStepBias allowed at each lookup.
  const GBufferImages g = read_gbuffer(renderer.gbuffer());
  nlohmann::json images = nlohmann::json::object();
  for (GBufferChannel ch : renderer.gbuffer().channels().list()) {
    const std::string name = std::string("gbuffer_") + channel_name(ch) + ".exr";
    write_exr(folder.file(name), renderer.gbuffer().read_back(ch));
    images[channel_name(ch)] = name;
  }
  const UniformValues u = reference_uniforms(compiled.style, frame);
  const ReferenceImage plain = evaluate_reference(compiled, g, u, bounded_reference(&renderer));
  const std::vector<double>& low = plain.color_low;
  const std::vector<double>& high = plain.color_high;
  // An entry must pass on the device that wrote it: a frame the reference does not trust here
  // (a parameter at a hard map step that the GPU's rounding puts a texel away) is no test of
  // another driver.
  const ErrorStats drawn = compare_images(renderer.color().pixels, {&plain.color, &low, &high}, 4, g, tolerance, &plain.drawn);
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
      {"checksums", checksums_of(folder.file(""))},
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
