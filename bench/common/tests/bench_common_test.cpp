// The parts of the harness that need no timing: 8-bit quantization, error metrics, statistics,
// the Pareto front, the plot writer's geometry, tables, and the artifact comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bitmap_font.h"
#include "bench/harness.h"
#include "bench/options.h"

namespace bench {
namespace {

TEST(Quantize, RoundsClampsAndKeepsNaN) {
  const auto q = quantize_unorm8({0.5f, -1.0f, 2.0f, 1.0f / 255.0f * 10.4f, NAN});
  EXPECT_FLOAT_EQ(q[0], 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(q[1], 0.0f);
  EXPECT_FLOAT_EQ(q[2], 1.0f);
  EXPECT_FLOAT_EQ(q[3], 10.0f / 255.0f);
  EXPECT_TRUE(std::isnan(q[4]));
}

// Two covered pixels and one uncovered one, whose error must not count.
Reference three_pixel_reference() {
  Reference r;
  r.gbuffer.width = 3;
  r.gbuffer.height = 1;
  r.gbuffer.normal = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0};
  r.plain.color = {0.5, 0.5, 0.5, 1, 0.25, 0.25, 0.25, 1, 0, 0, 0, 0};
  r.below = r.above = r.plain;
  return r;
}

TEST(ErrorMetrics, MaxMeanAndPsnrOverCoveredPixels) {
  const Reference ref = three_pixel_reference();
  // Pixel 0: red off by 0.1; pixel 1 exact; pixel 2 uncovered and wildly off.
  const std::vector<float> gpu = {0.6f, 0.5f, 0.5f, 1, 0.25f, 0.25f, 0.25f, 1, 9, 9, 9, 9};
  const ErrorStats e = measure_error(gpu, ref);
  EXPECT_EQ(e.covered, 2u);
  EXPECT_NEAR(e.max_abs, 0.1, 1e-6);
  EXPECT_NEAR(e.mean_abs, 0.1 / 8, 1e-6);
  const double mse = 0.1 * 0.1 / 8;
  EXPECT_NEAR(e.psnr, 10 * std::log10(1 / mse), 1e-3);
  EXPECT_NEAR(e.psnr, psnr_from_mse(mse), 1e-3);
  EXPECT_TRUE(std::isinf(psnr_from_mse(0)));
}

TEST(ErrorMetrics, NonFiniteIsCounted) {
  const Reference ref = three_pixel_reference();
  const std::vector<float> gpu = {NAN, 0.5f, 0.5f, 1, 0.25f, 0.25f, 0.25f, 1, 0, 0, 0, 0};
  const ErrorStats e = measure_error(quantize_unorm8(gpu), ref);
  EXPECT_EQ(e.non_finite, 1u);
  EXPECT_TRUE(std::isinf(e.max_abs));
}

TEST(Timing, MedianMinMaxAndRatios) {
  const Timing odd = summarize({5, 1, 3});
  EXPECT_EQ(odd.min, 1);
  EXPECT_EQ(odd.median, 3);
  EXPECT_EQ(odd.max, 5);
  EXPECT_EQ(summarize({4, 1, 2, 3}).median, 2.5);
  const Timing r = ratio_spread(summarize({10, 20}), summarize({15, 20}));
  EXPECT_DOUBLE_EQ(r.min, 1.0);
  EXPECT_DOUBLE_EQ(r.max, 1.5);
}

TEST(Timing, InterleavesCandidatesAndDropsWarmup) {
  std::vector<char> order;
  int calls = 0;
  const auto t = measure_interleaved({[&] { order.push_back('a'); return double(++calls); },
                                      [&] { order.push_back('b'); return double(++calls); }},
                                     3, 1);
  EXPECT_EQ(std::string(order.begin(), order.end()), "ab" "ab" "ba" "ab");  // warm-up, then alternating
  EXPECT_EQ(t[0].samples, (std::vector<double>{3, 6, 7}));
  EXPECT_EQ(t[1].samples, (std::vector<double>{4, 5, 8}));
}

TEST(Pareto, KeepsOnlyUndominatedPointsSortedByTime) {
  const std::vector<PlotPoint> pts = {
      {1.0, 1e-3, "default", true}, {0.8, 1e-2, "fast", false}, {1.2, 1e-5, "exact", false},
      {1.1, 1e-2, "worse", false},  {0.8, 2e-2, "dup", false},  {1.3, 1e-5, "slow-exact", false}};
  EXPECT_EQ(pareto_front(pts), (std::vector<size_t>{1, 0, 2}));
}

TEST(Plot, ImageHasTheSizeAndPointsWhereTheMappingPutsThem) {
  PlotSpec s;
  s.title = "toon";
  s.x_label = "time ratio";
  s.y_label = "mean abs error";
  s.points = {{1.0, 1e-3, "default", true}, {0.7, 1e-1, "fast", false}, {1.4, 1e-1, "bad", false}, {1.3, 0, "exact", false}};
  s.width = 640;
  s.height = 400;
  const RgbImage img = render_plot(s);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 400);
  ASSERT_EQ(img.pixels.size(), 640u * 400 * 3);
  const PlotMapping m = plot_mapping(s);
  auto colour_at = [&](double x, double y) {
    const uint8_t* p = img.at(static_cast<int>(std::lround(m.px(x))), static_cast<int>(std::lround(m.py(y))));
    return std::vector<int>{p[0], p[1], p[2]};
  };
  auto rgb = [](const uint8_t* c) { return std::vector<int>{c[0], c[1], c[2]}; };
  EXPECT_EQ(colour_at(1.0, 1e-3), rgb(kDefaultRgb));
  EXPECT_EQ(colour_at(0.7, 1e-1), rgb(kFrontRgb));
  EXPECT_EQ(colour_at(1.4, 1e-1), rgb(kPointRgb));  // dominated by "fast"
  EXPECT_EQ(colour_at(1.3, 0), rgb(kFrontRgb));     // zero error: on the floor, and on the front
  // Faster points lie to the left, larger errors above.
  EXPECT_LT(m.px(0.7), m.px(1.0));
  EXPECT_LT(m.py(1e-1), m.py(1e-3));
  // Nothing is drawn in an empty stretch of the plot area (between the grid lines).
  const uint8_t* empty = img.at(static_cast<int>(m.px(0.85)) + 3, static_cast<int>(m.py(3e-3)));
  EXPECT_EQ(rgb(empty), (std::vector<int>{255, 255, 255}));
}

TEST(Plot, WritesAPngOfThatSize) {
  PlotSpec s;
  s.points = {{1.0, 1e-3, "d", true}};
  const std::string path = (std::filesystem::temp_directory_path() / "stylc-bench-plot-test.png").string();
  write_plot_png(path, s);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  std::filesystem::remove(path);
}

TEST(Font, GlyphsDifferAndTextWidthAdds) {
  int lit = 0;
  const int w = draw_text("1e-3", 0, 0, 2, [&](int, int) { ++lit; });
  EXPECT_EQ(w, text_width("1e-3", 2));
  EXPECT_GT(lit, 4 * 4 * 4);  // every glyph lights several 2x2 blocks
  EXPECT_NE(std::vector<uint8_t>(glyph('0'), glyph('0') + 5), std::vector<uint8_t>(glyph('8'), glyph('8') + 5));
}

TEST(Markdown, TableEscapesPipes) {
  const std::string t = markdown_table({"a", "b"}, {{"x|y", "1"}});
  EXPECT_EQ(t, "| a | b |\n|---|---|\n| x\\|y | 1 |\n");
  EXPECT_EQ(fixed(1.23456, 2), "1.23");
  EXPECT_EQ(fixed(INFINITY, 2), "inf");
}

TEST(Compile, SettingsChangeArtifactsOrNot) {
  const std::string style = source_dir() + "/styles/toon.yaml";
  const auto base = compile_style(style);
  EXPECT_TRUE(same_artifacts(base, compile_style(style)));
  EXPECT_FALSE(same_artifacts(base, compile_style(style, {"map_resolution=16"})));
  EXPECT_GT(spirv_instructions(base), 10u);
  EXPECT_FALSE(rejected_setting("map_resolution=64").has_value());
  EXPECT_TRUE(rejected_setting("no_such_knob=1").has_value());
  EXPECT_THROW(compile_style(style, {"map_resolution=banana"}), std::runtime_error);
}

// The command line every bench shares (CLI11): values parsed, usage errors named; parse_options
// exits 2 with the message and the program's usage on them.
std::vector<char*> argv_of(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return argv;
}

std::string usage_error(std::vector<std::string> args) {
  args.insert(args.begin(), "bench");
  std::vector<char*> argv = argv_of(args);
  try {
    parse_command_line(static_cast<int>(argv.size()), argv.data());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, ParsesValuesAndRefusesUsageErrorsWithExit2) {
  std::vector<std::string> args{"bench", "--size", "640x360", "--repeats", "0", "--warmup", "2", "--styles", "toon,cel", "--out=dir"};
  std::vector<char*> argv = argv_of(args);
  const Options o = parse_command_line(static_cast<int>(argv.size()), argv.data());
  EXPECT_EQ(o.width, 640u);
  EXPECT_EQ(o.height, 360u);
  EXPECT_EQ(o.repeats, 1);  // at least one timed round
  EXPECT_EQ(o.warmup, 2);
  EXPECT_EQ(o.styles, "toon,cel");
  EXPECT_EQ(o.out, "dir");
  EXPECT_EQ(o.mesh, "builtin:knot");
  EXPECT_EQ(usage_error({"--frobnicate", "1"}), "The following arguments were not expected: 1 --frobnicate");
  EXPECT_EQ(usage_error({"--repeats", "-1"}), "--repeats: Value -1 not in range 0 to 1000000");
  EXPECT_EQ(usage_error({"--size", "640x"}), "--size takes WxH, e.g. 1920x1080");
  EXPECT_EQ(usage_error({"--size", "99999999999x1"}), "--size takes WxH, e.g. 1920x1080");
  EXPECT_EQ(usage_error({"--size", "9000x10"}), "--size must be between 1x1 and 8192x8192");
  EXPECT_EQ(usage_error({"--out"}), "--out: 1 required TEXT missing");
  EXPECT_EQ(usage_error({"--help"}), "");
  // The process: exit 2, the message, then the program's usage.
  std::vector<std::string> bad{"bench", "--size", "0x0"};
  std::vector<char*> bad_argv = argv_of(bad);
  testing::FLAGS_gtest_death_test_style = "threadsafe";  // the runtime's libraries start threads
  EXPECT_EXIT(parse_options(3, bad_argv.data(), "usage: bench\n"), testing::ExitedWithCode(2),
              "error: --size must be between 1x1 and 8192x8192\nusage: bench");
}

}  // namespace
}  // namespace bench
