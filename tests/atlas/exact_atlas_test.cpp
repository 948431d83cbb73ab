// The atlas checked on its own, against maps computed here from their definitions in
// docs/style-format.md ("Maps": stops, interpolation, paint ops, baking), in double precision,
// from the style file as written (yaml-cpp, not stylc's reader), and compared with the atlas file
// stylc writes (read with OpenImageIO, not stylc's reader): every texel within half a
// quantization step of the exact value. Nothing here shares code with the compiler's resolver or
// map baker, so a fault in reading, resolving or baking a map (a stop moved by a texel, a paint op
// on the wrong texels, a blur of the wrong width) fails here even where the validation against
// the CPU reference, which reads the atlas, cannot see it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <OpenImageIO/imageio.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using Value = std::array<double, 4>;  // RGBA; a value map is (v, v, v, 1)

struct Stop {
  double position;
  Value value;
};

Value parse_value(const YAML::Node& n) {
  if (n.IsScalar()) {
    const std::string s = n.as<std::string>();
    if (!s.empty() && s[0] == '#') {  // "#rrggbb" or "#rrggbbaa"
      Value v{0, 0, 0, 1};
      for (size_t k = 0; k < (s.size() - 1) / 2; ++k) v[k] = std::stoi(s.substr(1 + 2 * k, 2), nullptr, 16) / 255.0;
      return v;
    }
    const double x = n.as<double>();
    return {x, x, x, 1};
  }
  Value v{0, 0, 0, 1};  // [r, g, b] or [r, g, b, a]
  for (size_t k = 0; k < n.size(); ++k) v[k] = n[k].as<double>();
  return v;
}

// The value at t between the stops (docs: before the first stop the first value holds, after
// the last the last; at a hard step the later stop's value applies).
Value at(const std::vector<Stop>& stops, const std::string& interpolation, double t) {
  int k = -1;
  for (int i = 0; i < static_cast<int>(stops.size()); ++i)
    if (stops[i].position <= t) k = i;
  if (k < 0) return stops.front().value;
  if (k + 1 == static_cast<int>(stops.size())) return stops.back().value;
  const Stop& a = stops[k];
  const Stop& b = stops[k + 1];
  double s = (t - a.position) / (b.position - a.position);
  if (interpolation == "smooth") s = s * s * (3 - 2 * s);
  if (interpolation == "constant") s = 0;
  Value v;
  for (int c = 0; c < 4; ++c) v[c] = a.value[c] + (b.value[c] - a.value[c]) * s;
  return v;
}

// One image row, pixel j the value at j / (W - 1), channels normalized as stored.
// The file's values as stored: OpenImageIO premultiplies a PNG's colour by its alpha unless told.
std::unique_ptr<OIIO::ImageInput> open_as_stored(const fs::path& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageInput::open(path.string(), &config);
}

std::vector<Value> image_row(const fs::path& path, int row) {
  auto in = open_as_stored(path);
  EXPECT_TRUE(in) << path;
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  std::vector<Value> out;
  for (int j = 0; j < spec.width; ++j) {
    const float* p = &pixels[(static_cast<size_t>(row) * spec.width + j) * spec.nchannels];
    out.push_back(spec.nchannels == 1 ? Value{p[0], p[0], p[0], 1} : Value{p[0], p[1], p[2], spec.nchannels == 4 ? p[3] : 1.0});
  }
  return out;
}

// A map's N texels, texel i the map's value at i / (N - 1), then its paint ops in order.
std::vector<Value> exact_map(const YAML::Node& map, int n, const fs::path& style_dir) {
  const std::string interpolation = map["interpolation"] ? map["interpolation"].as<std::string>() : "linear";
  std::vector<Value> t(n);
  if (map["image"]) {
    const std::vector<Value> row = image_row(style_dir / map["image"].as<std::string>(), map["row"] ? map["row"].as<int>() : 0);
    const int w = static_cast<int>(row.size());
    for (int i = 0; i < n; ++i) {
      // Resampled linearly, or nearest for a constant map (docs: image maps).
      const double x = static_cast<double>(i) / (n - 1) * (w - 1);
      const int j = std::min(static_cast<int>(std::floor(x)), w - 2);
      const double f = x - j;
      for (int c = 0; c < 4; ++c)
        t[i][c] = interpolation == "constant" ? row[static_cast<int>(std::lround(x))][c] : row[j][c] + (row[j + 1][c] - row[j][c]) * f;
    }
  } else {
    std::vector<Stop> stops;
    for (const auto& s : map["stops"]) stops.push_back({s[0].as<double>(), parse_value(s[1])});
    for (int i = 0; i < n; ++i) t[i] = at(stops, interpolation, static_cast<double>(i) / (n - 1));
  }
  for (const auto& op : map["paint"]) {
    const std::string tool = op["tool"].as<std::string>();
    const double a = op["range"][0].as<double>(), b = op["range"][1].as<double>();
    const auto inside = [&](int i) {
      const double x = static_cast<double>(i) / (n - 1);
      return a <= x && x <= b;
    };
    std::vector<Value> before = t;
    for (int i = 0; i < n; ++i) {
      if (!inside(i)) continue;
      const double x = static_cast<double>(i) / (n - 1);
      if (tool == "flat") {
        t[i] = parse_value(op["value"]);
      } else if (tool == "gradient") {
        const Value from = parse_value(op["from"]), to = parse_value(op["to"]);
        const double s = b > a ? (x - a) / (b - a) : 0.0;
        for (int c = 0; c < 4; ++c) t[i][c] = from[c] + (to[c] - from[c]) * s;
      } else if (tool == "blur") {
        // A Gaussian of sigma in parameter units, over the texels within ceil(4 sigma (N - 1)) of
        // this one, cut off at the ends of the map, its weights renormalized.
        const double sigma = op["sigma"].as<double>();
        const double reach = std::ceil(4 * sigma * (n - 1));
        Value sum{0, 0, 0, 0};
        double weights = 0;
        for (int j = 0; j < n; ++j) {
          if (std::abs(j - i) > reach) continue;
          const double d = (static_cast<double>(j) - i) / (n - 1);
          const double w = std::exp(-0.5 * (d / sigma) * (d / sigma));
          for (int c = 0; c < 4; ++c) sum[c] += w * before[j][c];
          weights += w;
        }
        for (int c = 0; c < 4; ++c) t[i][c] = sum[c] / weights;
      } else {
        ADD_FAILURE() << "unknown paint tool " << tool;
      }
    }
  }
  return t;
}

std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, got);
  const int status = pclose(p);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : out.empty() ? "failed" : out;
}

struct Checked {
  int maps = 0, texels = 0, painted = 0, images = 0;
};

// Compiles `style` with `flags`, then compares every atlas row with its exact map.
void check_style(const fs::path& style, const std::string& flags, const fs::path& dir, Checked& checked) {
  const fs::path out = dir / "s.glsl";
  const std::string failed = run(std::string(STYLC_BINARY) + " " + style.string() + " " + flags + " -o " + out.string());
  ASSERT_EQ(failed, "") << style;
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(dir / "s.json"));
  if (manifest["atlas"].is_null()) return;
  const YAML::Node doc = YAML::LoadFile(style.string());
  const std::string format = manifest["atlas"]["format"];
  const double step = format == "unorm8" ? 1.0 / 255 : format == "unorm16" ? 1.0 / 65535 : 0.0;
  auto in = open_as_stored(dir / manifest["atlas"]["file"].get<std::string>());
  ASSERT_TRUE(in) << style;
  const OIIO::ImageSpec spec = in->spec();
  ASSERT_EQ(spec.nchannels, 4);
  ASSERT_EQ(spec.width, manifest["atlas"]["width"].get<int>());
  std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * 4);
  in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data());
  int default_resolution = 256;
  if (doc["quality"] && doc["quality"]["map_resolution"]) default_resolution = doc["quality"]["map_resolution"].as<int>();
  const size_t override_at = flags.find("--map-resolution ");
  if (override_at != std::string::npos) default_resolution = std::stoi(flags.substr(override_at + 17));
  for (const auto& row : manifest["atlas"]["rows"]) {
    const std::string name = row["map"];
    const YAML::Node map = doc["maps"][name];
    ASSERT_TRUE(map) << style << ": the atlas has a row for '" << name << "', which the style does not define";
    int n = map["resolution"] ? map["resolution"].as<int>() : default_resolution;
    if (map["image"] && !map["resolution"]) n = static_cast<int>(image_row(style.parent_path() / map["image"].as<std::string>(), 0).size());
    ASSERT_EQ(row["resolution"].get<int>(), n) << style << " map " << name;
    const std::vector<Value> exact = exact_map(map, n, style.parent_path());
    const int r = row["row"];
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 4; ++c) {
        const double stored = pixels[(static_cast<size_t>(r) * spec.width + i) * 4 + c];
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

std::vector<fs::path> corpus() {
  std::vector<fs::path> styles;
  for (const char* dir : {"styles", "tests/golden/good", "tests/stylegen/regressions"})
    for (const auto& e : fs::directory_iterator(fs::path(STYLC_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml") styles.push_back(e.path());
  std::sort(styles.begin(), styles.end());
  return styles;
}

class ExactAtlas : public testing::TestWithParam<std::string> {};

// Every style of the corpus, at its own resolutions and at an odd small one (17 texels put stops
// between texels), in each atlas format.
TEST_P(ExactAtlas, EveryTexelIsWithinHalfAQuantizationStepOfTheExactMap) {
  const fs::path dir = fs::temp_directory_path() / ("exact-atlas-" + std::to_string(getpid()));
  fs::create_directories(dir);
  Checked checked;
  for (const fs::path& style : corpus()) check_style(style, GetParam(), dir, checked);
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
