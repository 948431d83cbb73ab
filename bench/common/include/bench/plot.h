#pragma once
// Pareto plots drawn by the project itself: error on a log y axis against time ratio on x, the
// default setting highlighted, the Pareto front (no other point both faster and more accurate)
// connected. Written with OpenImageIO; text uses the hand-written bitmap font of bitmap_font.h.
#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct PlotPoint {
  double x = 0;  // time ratio to the default
  double y = 0;  // error (> 0; zeros are drawn on the axis floor)
  std::string label;
  bool highlight = false;  // the default setting
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<PlotPoint> points;
  int width = 900, height = 600;
};

// Indices of the points on the Pareto front (minimizing both x and y), sorted by x. A point is
// dropped when another is <= in both and < in one.
std::vector<size_t> pareto_front(const std::vector<PlotPoint>& points);

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGB, row 0 on top
  const uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Where the plot puts a data point, in pixels (for tests and labels).
struct PlotMapping {
  double x0, x1, log_y0, log_y1;  // data ranges
  int left, right, top, bottom;   // plot area in pixels
  double px(double x) const;
  double py(double y) const;      // y <= 0 maps to the floor
};
PlotMapping plot_mapping(const PlotSpec& spec);

inline constexpr uint8_t kPointRgb[3] = {90, 90, 200};     // ordinary settings
inline constexpr uint8_t kFrontRgb[3] = {20, 140, 60};     // on the Pareto front
inline constexpr uint8_t kDefaultRgb[3] = {220, 30, 30};   // the default

RgbImage render_plot(const PlotSpec& spec);
// Renders and writes a PNG atomically. Throws std::runtime_error on failure.
void write_plot_png(const std::string& path, const PlotSpec& spec);
void write_rgb_png(const std::string& path, const RgbImage& image);

}  // namespace bench
