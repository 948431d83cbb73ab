#include "bench/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include "bench/bitmap_font.h"

namespace bench {
namespace {

constexpr uint8_t kBlack[3] = {0, 0, 0};
constexpr uint8_t kGrid[3] = {225, 225, 225};
constexpr uint8_t kText[3] = {60, 60, 60};
constexpr uint8_t kDefaultLine[3] = {240, 170, 170};

class Canvas {
 public:
  explicit Canvas(RgbImage& img) : img_(img) {}
  void set(int x, int y, const uint8_t* c) {
    if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return;
    std::copy(c, c + 3, &img_.pixels[(static_cast<size_t>(y) * img_.width + x) * 3]);
  }
  void line(double x0, double y0, double x1, double y1, const uint8_t* c, int thick = 1) {
    const int n = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))), y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      for (int dy = -(thick / 2); dy <= (thick - 1) / 2; ++dy)
        for (int dx = -(thick / 2); dx <= (thick - 1) / 2; ++dx) set(x + dx, y + dy, c);
    }
  }
  void disc(double cx, double cy, double r, const uint8_t* c) {
    for (int y = static_cast<int>(cy - r) - 1; y <= static_cast<int>(cy + r) + 1; ++y)
      for (int x = static_cast<int>(cx - r) - 1; x <= static_cast<int>(cx + r) + 1; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) set(x, y, c);
  }
  void text(const std::string& s, int x, int y, int scale, const uint8_t* c) {
    draw_text(s, x, y, scale, [&](int px, int py) { set(px, py, c); });
  }

 private:
  RgbImage& img_;
};

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// A 1-2-5 step giving at most about eight ticks over `range`.
double nice_step(double range) {
  const double raw = range / 8;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

}  // namespace

std::vector<size_t> pareto_front(const std::vector<PlotPoint>& pts) {
  std::vector<size_t> front;
  for (size_t i = 0; i < pts.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < pts.size() && !dominated; ++j)
      dominated = j != i && pts[j].x <= pts[i].x && pts[j].y <= pts[i].y && (pts[j].x < pts[i].x || pts[j].y < pts[i].y);
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) { return pts[a].x < pts[b].x; });
  return front;
}

double PlotMapping::px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }

double PlotMapping::py(double y) const {
  const double ly = y > 0 ? std::clamp(std::log10(y), log_y0, log_y1) : log_y0;
  return bottom - (ly - log_y0) / (log_y1 - log_y0) * (bottom - top);
}

PlotMapping plot_mapping(const PlotSpec& s) {
  PlotMapping m{};
  m.left = 90;
  m.right = s.width - 40;
  m.top = 50;
  m.bottom = s.height - 60;
  double xmin = 1, xmax = 1, ymin = INFINITY, ymax = 0;
  bool zero = false;
  for (const auto& p : s.points) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    if (p.y > 0) {
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
    } else {
      zero = true;
    }
  }
  const double pad = std::max(0.05, 0.06 * (xmax - xmin));
  m.x0 = xmin - pad;
  m.x1 = xmax + pad;
  if (ymax <= 0) ymin = 1e-4, ymax = 1e-2;
  m.log_y0 = std::floor(std::log10(ymin)) - (zero ? 1 : 0);
  m.log_y1 = std::ceil(std::log10(ymax));
  if (m.log_y1 <= m.log_y0) m.log_y1 = m.log_y0 + 1;
  return m;
}

RgbImage render_plot(const PlotSpec& s) {
  RgbImage img;
  img.width = s.width;
  img.height = s.height;
  img.pixels.assign(static_cast<size_t>(s.width) * s.height * 3, 255);
  Canvas c(img);
  const PlotMapping m = plot_mapping(s);

  // Grid, ticks and their labels.
  for (double d = m.log_y0; d <= m.log_y1 + 1e-9; d += 1) {
    const double y = m.py(std::pow(10.0, d));
    c.line(m.left, y, m.right, y, kGrid);
    char buf[16];
    std::snprintf(buf, sizeof buf, "1e%d", static_cast<int>(d));
    const bool floor_of_zeros = d == m.log_y0 && std::any_of(s.points.begin(), s.points.end(), [](auto& p) { return p.y <= 0; });
    const std::string label = floor_of_zeros ? std::string("<=") + buf : buf;
    c.text(label, m.left - 8 - text_width(label, 1), static_cast<int>(y) - 3, 1, kText);
  }
  const double step = nice_step(m.x1 - m.x0);
  for (double x = std::ceil(m.x0 / step) * step; x <= m.x1; x += step) {
    const double px = m.px(x);
    c.line(px, m.top, px, m.bottom, kGrid);
    const std::string label = tick_label(x);
    c.text(label, static_cast<int>(px) - text_width(label, 1) / 2, m.bottom + 8, 1, kText);
  }
  c.line(m.px(1.0), m.top, m.px(1.0), m.bottom, kDefaultLine);
  c.line(m.left, m.bottom, m.right, m.bottom, kBlack);
  c.line(m.left, m.top, m.left, m.bottom, kBlack);

  c.text(s.title, m.left, 14, 2, kBlack);
  c.text(s.x_label, (m.left + m.right - text_width(s.x_label, 1)) / 2, m.bottom + 28, 1, kBlack);
  c.text(s.y_label, 8, m.top - 14, 1, kBlack);

  // The front, then every point, then the labels on top.
  const std::vector<size_t> front = pareto_front(s.points);
  for (size_t k = 1; k < front.size(); ++k) {
    const auto& a = s.points[front[k - 1]];
    const auto& b = s.points[front[k]];
    c.line(m.px(a.x), m.py(a.y), m.px(b.x), m.py(b.y), kFrontRgb, 2);
  }
  for (size_t i = 0; i < s.points.size(); ++i) {
    const auto& p = s.points[i];
    const bool on_front = std::find(front.begin(), front.end(), i) != front.end();
    if (!p.highlight) c.disc(m.px(p.x), m.py(p.y), 4, on_front ? kFrontRgb : kPointRgb);
  }
  for (const auto& p : s.points)
    if (p.highlight) c.disc(m.px(p.x), m.py(p.y), 6, kDefaultRgb);
  // Labels, the default's first; one that would overlap a label already placed tries a few
  // positions above and below, and is left out (the table has it) when none is free.
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  std::vector<size_t> order(s.points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_partition(order.begin(), order.end(), [&](size_t i) { return s.points[i].highlight; });
  for (size_t i : order) {
    const auto& p = s.points[i];
    const int w = text_width(p.label, 1);
    const int right = static_cast<int>(m.px(p.x)) + 7;
    const int x = right + w < s.width ? right : static_cast<int>(m.px(p.x)) - 7 - w;
    for (int dy : {-10, 4, -20, 14, -30, 24}) {
      const Box b{x - 1, static_cast<int>(m.py(p.y)) + dy - 1, x + w + 1, static_cast<int>(m.py(p.y)) + dy + kGlyphHeight + 1};
      const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const Box& o) {
        return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1;
      });
      if (overlaps) continue;
      placed.push_back(b);
      c.text(p.label, x, b.y0 + 1, 1, p.highlight ? kDefaultRgb : kText);
      break;
    }
  }
  return img;
}

void write_rgb_png(const std::string& path, const RgbImage& img) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
  if (!out) throw std::runtime_error("cannot write " + path + ": no PNG writer in OpenImageIO");
  OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
  bool ok = out->open(tmp, spec) && out->write_image(OIIO::TypeDesc::UINT8, img.pixels.data());
  ok = out->close() && ok;
  if (!ok) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  }
  std::filesystem::rename(tmp, path);
}

void write_plot_png(const std::string& path, const PlotSpec& spec) { write_rgb_png(path, render_plot(spec)); }

}  // namespace bench
