#include "exact_maps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace independent {
namespace fs = std::filesystem;
namespace {


struct Stop {
  double position;
  Value value;
};

}  // namespace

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
static Value at(const std::vector<Stop>& stops, const std::string& interpolation, double t) {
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

static std::vector<Value> image_row(const fs::path& path, int row) {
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


int map_resolution(const YAML::Node& map, int default_resolution, const fs::path& style_dir) {
  if (map["resolution"]) return map["resolution"].as<int>();
  if (map["image"]) return static_cast<int>(image_row(style_dir / map["image"].as<std::string>(), 0).size());
  return default_resolution;
}

Value lookup(const std::vector<Value>& texels, bool constant, double u) {
  const int n = static_cast<int>(texels.size());
  const double x = std::clamp(u, 0.0, 1.0) * (n - 1);
  if (constant) return texels[static_cast<int>(std::lround(x))];
  const int a = static_cast<int>(std::floor(x)), b = std::min(a + 1, n - 1);
  const double f = x - a;
  Value v;
  for (int c = 0; c < 4; ++c) v[c] = texels[a][c] + (texels[b][c] - texels[a][c]) * f;
  return v;
}

}  // namespace independent
