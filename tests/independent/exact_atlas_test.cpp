// The atlas checked on its own, against maps computed here from their definitions in
// docs/style-format.md ("Maps": stops, interpolation, paint ops, baking), in double precision,
// from the style file as written (yaml-cpp, not stylc's reader), and compared with the atlas file
// stylc writes (read with OpenImageIO, not stylc's reader): every texel within half a
// quantization step of the exact value. Nothing here shares code with the compiler's resolver or
// map baker, so a fault in reading, resolving or baking a map (a stop moved by a texel, a paint op
// on the wrong texels, a blur of the wrong width) fails here even where the validation against
// the CPU reference, which reads the atlas, cannot see it.
#include <gtest/gtest.h>

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exact_maps.h"
#include "harness.h"

namespace {
namespace fs = std::filesystem;
using namespace independent;
struct Checked {
  int maps = 0, texels = 0, painted = 0, images = 0;
};

// Compiles `style` with `flags`, then compares every atlas row with its exact map.
void check_style(const fs::path& style, const std::string& flags, const fs::path& dir, Checked& checked) {
  const fs::path out = dir / "s.glsl";
  const std::string failed = run_ok(std::string(STYLC_BINARY) + " " + style.string() + " " + flags + " -o " + out.string());
  ASSERT_EQ(failed, "") << style;
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(dir / "s.json"));
  if (manifest["atlas"].is_null()) return;
  const YAML::Node doc = YAML::LoadFile(style.string());
  const std::string format = manifest["atlas"]["format"];
  const double step = format == "unorm8" ? 1.0 / 255 : format == "unorm16" ? 1.0 / 65535 : 0.0;
  const Image atlas = read_image(dir / manifest["atlas"]["file"].get<std::string>());
  ASSERT_EQ(atlas.channels, 4) << style;
  ASSERT_EQ(atlas.width, manifest["atlas"]["width"].get<int>());
  int default_resolution = 256;
  if (doc["quality"] && doc["quality"]["map_resolution"]) default_resolution = doc["quality"]["map_resolution"].as<int>();
  const size_t override_at = flags.find("--map-resolution ");
  if (override_at != std::string::npos) default_resolution = std::stoi(flags.substr(override_at + 17));
  for (const auto& row : manifest["atlas"]["rows"]) {
    const std::string name = row["map"];
    const YAML::Node map = doc["maps"][name];
    ASSERT_TRUE(map) << style << ": the atlas has a row for '" << name << "', which the style does not define";
    const int n = map_resolution(map, default_resolution, style.parent_path());
    ASSERT_EQ(row["resolution"].get<int>(), n) << style << " map " << name;
    const std::vector<Value> exact = exact_map(map, n, style.parent_path());
    const int r = row["row"];
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 4; ++c) {
        const double stored = atlas.at(i, r)[c];
        // Half a quantization step, plus float32 rounding of the exact value (float32 atlases).
        const double bound = step / 2 + 1e-6 * std::max(1.0, std::abs(exact[i][c]));
        ASSERT_LE(std::abs(stored - exact[i][c]), bound)
            << style << " " << flags << ": map '" << name << "' texel " << i << " of " << n << " channel " << c << ": atlas "
            << stored << ", exact " << exact[i][c];
      }
      ++checked.texels;
    }
    ++checked.maps;
    checked.painted += map["paint"] ? 1 : 0;
    checked.images += map["image"] ? 1 : 0;
  }
}

class ExactAtlas : public testing::TestWithParam<std::string> {};

// Every style of the corpus, at its own resolutions and at an odd small one (17 texels put stops
// between texels), in each atlas format.
TEST_P(ExactAtlas, EveryTexelIsWithinHalfAQuantizationStepOfTheExactMap) {
  const fs::path dir = fs::temp_directory_path() / ("exact-atlas-" + std::to_string(getpid()));
  fs::create_directories(dir);
  Checked checked;
  for (const fs::path& style : style_corpus()) check_style(style, GetParam(), dir, checked);
  std::cout << checked.maps << " maps (" << checked.painted << " painted, " << checked.images << " from images), "
            << checked.texels << " texels checked with " << GetParam() << "\n";
  EXPECT_GE(checked.maps, 25);
  EXPECT_GE(checked.painted, 4);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Formats, ExactAtlas,
                         testing::Values("--atlas-format unorm8", "--atlas-format unorm16", "--atlas-format float32",
                                         "--atlas-format unorm8 --map-resolution 17"),
                         [](const auto& info) {
                           std::string n = info.param.substr(15);
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
