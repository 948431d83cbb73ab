// stylc/image_io.h: PNG in-process, everything else through the image module, loaded on first
// use from $STYLC_IMAGE_MODULE if set, else relative to the binary that holds this code
// (bin/../lib/stylc in the build tree, BINDIR/../LIBDIR/stylc in an install), then the build
// and install paths compiled in.
#include "stylc/image_io.h"

#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <string_view>
#include <mutex>

#include "image/exr_header.h"
#include "image/png_io.h"

#ifndef STYLC_IMAGE_MODULE_BUILD_PATH
#define STYLC_IMAGE_MODULE_BUILD_PATH ""
#endif
#ifndef STYLC_IMAGE_MODULE_FROM_BINDIR
#define STYLC_IMAGE_MODULE_FROM_BINDIR "../lib/stylc"
#endif
#ifndef STYLC_IMAGE_MODULE_INSTALL_PATH
#define STYLC_IMAGE_MODULE_INSTALL_PATH ""
#endif

namespace stylc::image {
namespace {

namespace fs = std::filesystem;

struct Module {
  int (*probe)(const char*, int*, int*, int*, char*, int) = nullptr;
  int (*read_rows)(const char*, int, int, float*, char*, int) = nullptr;
  int (*write)(const char*, const char*, int, int, int, int, const void*, char*, int) = nullptr;
  std::string error;  // why it could not be loaded
};

std::once_flag g_once;
Module g_module;
std::atomic<bool> g_loaded{false};

std::vector<std::string> candidates() {
  std::vector<std::string> out;
  // Set, it is the only place looked at (to pin a module, or to run without one).
  if (const char* env = std::getenv("STYLC_IMAGE_MODULE"); env && *env) return {env};
  // The binary holding this code: a shared library's own path from dladdr, else the executable
  // (/proc/self/exe: dladdr would give argv[0], which need not be a path).
  fs::path self;
  Dl_info info{};
  std::error_code ec;
  if (dladdr(reinterpret_cast<void*>(&candidates), &info) && info.dli_fname &&
      std::string_view(info.dli_fname).find(".so") != std::string_view::npos)
    self = fs::canonical(info.dli_fname, ec);
  if (self.empty()) self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !self.empty()) {
    const fs::path here = self.parent_path();
    // The build tree's layout (bin/, lib/stylc/), then the install's (BINDIR to LIBDIR/stylc).
    out.push_back((here / "../lib/stylc/libstylc_image.so").lexically_normal().string());
    out.push_back((here / STYLC_IMAGE_MODULE_FROM_BINDIR / "libstylc_image.so").lexically_normal().string());
    out.push_back((here / "stylc/libstylc_image.so").string());
  }
  for (const char* p : {STYLC_IMAGE_MODULE_BUILD_PATH, STYLC_IMAGE_MODULE_INSTALL_PATH})
    if (*p) out.push_back(p);
  return out;
}

void load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      tried += std::string(tried.empty() ? "" : "; ") + dlerror();
      continue;
    }
    auto abi = reinterpret_cast<int (*)()>(dlsym(h, "stylc_image_module_abi"));
    g_module.probe = reinterpret_cast<decltype(g_module.probe)>(dlsym(h, "stylc_image_probe"));
    g_module.read_rows = reinterpret_cast<decltype(g_module.read_rows)>(dlsym(h, "stylc_image_read_rows"));
    g_module.write = reinterpret_cast<decltype(g_module.write)>(dlsym(h, "stylc_image_write"));
    if (abi && abi() == 1 && g_module.probe && g_module.read_rows && g_module.write) {
      g_loaded = true;
      return;
    }
    tried += std::string(tried.empty() ? "" : "; ") + path + " is not a stylc image module of this version";
  }
  g_module.error = "the image module libstylc_image.so (OpenImageIO) is not installed" +
                   (tried.empty() ? std::string() : " (" + tried + ")") + "; PNG works without it";
}

const Module* module(std::string& error) {
  std::call_once(g_once, load);
  if (g_loaded) return &g_module;
  error = g_module.error;
  return nullptr;
}

bool file_check(const std::string& path, std::string& error) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    error = fs::exists(path, ec) ? "not a regular file" : "no such file";
    return false;
  }
  // Before OpenEXR sees it: it allocates what a header claims (image/exr_header.h).
  if (std::string problem = exr_header_problem(path); !problem.empty()) {
    error = "not a valid OpenEXR file: " + problem;
    return false;
  }
  return true;
}

// Found by the image fuzzer: an EXR of 908 bytes claiming a line 8,454,145 pixels wide took
// 13 s of CPU per row read. What read_row() and read() decode is bounded by the header.
bool size_allowed(const Info& info, std::string& error) {
  if (info.width >= 1 && info.width <= kMaxWidth && info.height >= 1 && info.height <= kMaxHeight && info.channels >= 1 &&
      info.channels <= kMaxChannels)
    return true;
  error = "unsupported image size " + std::to_string(info.width) + "x" + std::to_string(info.height) + "x" +
          std::to_string(info.channels) + " (at most " + std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight) + ")";
  return false;
}

}  // namespace

bool module_loaded() { return g_loaded; }

std::optional<Info> probe(const std::string& path, std::string& error) {
  if (!file_check(path, error)) return std::nullopt;
  Info info;
  if (is_png_path(path)) {
    if (!png_probe(path, info, error)) return std::nullopt;
    return info;
  }
  const Module* m = module(error);
  if (!m) return std::nullopt;
  char err[512] = {0};
  if (!m->probe(path.c_str(), &info.width, &info.height, &info.channels, err, sizeof err)) {
    error = err;
    return std::nullopt;
  }
  return info;
}

std::optional<std::vector<float>> read_row(const std::string& path, int row, std::string& error) {
  if (!file_check(path, error)) return std::nullopt;
  if (is_png_path(path)) {
    Info info;
    if (!png_probe(path, info, error) || !size_allowed(info, error)) return std::nullopt;
    std::vector<float> pixels;
    if (!png_read(path, row, size_t{1} << 30, info, pixels, error)) return std::nullopt;
    return pixels;
  }
  auto info = probe(path, error);
  if (!info || !size_allowed(*info, error)) return std::nullopt;
  if (row < 0 || row >= info->height) {
    error = "row " + std::to_string(row) + " is outside the image (height " + std::to_string(info->height) + ")";
    return std::nullopt;
  }
  std::vector<float> pixels(static_cast<size_t>(info->width) * info->channels);
  char err[512] = {0};
  if (!module(error)->read_rows(path.c_str(), row, row + 1, pixels.data(), err, sizeof err)) {
    error = err;
    return std::nullopt;
  }
  return pixels;
}

std::optional<Pixels> read(const std::string& path, size_t max_bytes, std::string& error) {
  if (!file_check(path, error)) return std::nullopt;
  Pixels out;
  if (is_png_path(path)) {
    Info info;
    if (!png_probe(path, info, error) || !size_allowed(info, error)) return std::nullopt;
    if (!png_read(path, -1, max_bytes, out.info, out.data, error)) return std::nullopt;
    return out;
  }
  auto info = probe(path, error);
  if (!info || !size_allowed(*info, error)) return std::nullopt;
  if (info->width <= 0 || info->height <= 0 || info->channels <= 0 ||
      static_cast<double>(info->width) * info->height * info->channels * sizeof(float) > static_cast<double>(max_bytes)) {
    error = "image too large or empty: " + std::to_string(info->width) + "x" + std::to_string(info->height) + "x" +
            std::to_string(info->channels);
    return std::nullopt;
  }
  out.info = *info;
  out.data.resize(static_cast<size_t>(info->width) * info->height * info->channels);
  char err[512] = {0};
  if (!module(error)->read_rows(path.c_str(), 0, info->height, out.data.data(), err, sizeof err)) {
    error = err;
    return std::nullopt;
  }
  return out;
}

bool write(const std::string& path, const std::string& format, int width, int height, int channels, Type type,
           const void* data, std::string& error) {
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4) {
    error = "the image is empty or has an unsupported channel count";
    return false;
  }
  if (format == "png") {
    if (type == Type::F32) {
      error = "PNG holds 8- or 16-bit samples";
      return false;
    }
    return png_write(path, width, height, channels, type == Type::U8 ? 8 : 16, data, error);
  }
  const Module* m = module(error);
  if (!m) return false;
  char err[512] = {0};
  if (!m->write(format.c_str(), path.c_str(), width, height, channels, static_cast<int>(type), data, err, sizeof err)) {
    error = err;
    return false;
  }
  return true;
}

}  // namespace stylc::image
