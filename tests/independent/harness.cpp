#include "harness.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>

#include "exact_maps.h"

namespace independent {
namespace fs = std::filesystem;

std::string run_ok(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return "cannot run " + command;
  char buf[4096];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, got);
  const int status = pclose(p);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : out.empty() ? "failed: " + command : out;
}

std::vector<fs::path> style_corpus() {
  std::vector<fs::path> styles;
  for (const char* dir : {"styles", "tests/golden/good", "tests/stylegen/regressions"})
    for (const auto& e : fs::directory_iterator(fs::path(STYLC_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml") styles.push_back(e.path());
  std::sort(styles.begin(), styles.end());
  return styles;
}

Image read_image(const fs::path& path) {
  Image img;
  auto in = open_as_stored(path);
  if (!in) return img;
  const OIIO::ImageSpec& spec = in->spec();
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.pixels.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data())) img.width = 0;
  return img;
}

}  // namespace independent
