// stylrun --serve as a user runs it: a child process on a style file in a temporary folder, its
// URL read from its first line of output, then HTTP to 127.0.0.1 only (a few dozen requests, each
// with a timeout). A frame equals stylrun's own image of the same view; a saved edit shows as a
// new version with a new image; a broken file gives its located diagnostics while the last good
// image is still served; the server refuses other hosts, names no file, and listens on loopback.
#include <gtest/gtest.h>
#include <zlib.h>

#include "live_server_support.h"
#include "stylc/image_io.h"

using namespace live_test;

namespace {

// "light.key=x,y,z" for the world direction at (azimuth, elevation) in degrees.
std::string light_query(const std::string& name, float azimuth, float elevation) {
  const float a = azimuth * 3.14159265f / 180, e = elevation * 3.14159265f / 180;
  std::ostringstream q;
  q << "light." << name << "=" << std::cos(e) * std::sin(a) << "," << std::sin(e) << "," << std::cos(e) * std::cos(a);
  return q.str();
}

struct FrameDiff {
  int differ = 0, covered = 0;
};

// A frame's RGBA8 bytes against a PNG stylrun wrote: bytes more than 1 apart, covered pixels.
FrameDiff compare_frame(const std::string& bytes, const fs::path& png) {
  std::string error;
  auto img = stylc::image::read(png.string(), size_t{1} << 26, error);
  EXPECT_TRUE(img) << error;
  FrameDiff d;
  if (!img || img->data.size() != bytes.size()) return {-1, 0};
  for (size_t i = 0; i < bytes.size(); ++i) {
    const int a = static_cast<unsigned char>(bytes[i]), b = static_cast<int>(std::lround(img->data[i] * 255));
    d.differ += std::abs(a - b) > 1;
    if (i % 4 == 3) d.covered += a > 0;
  }
  return d;
}

}  // namespace

TEST(LiveServer, AFrameIsStylrunsImageOfTheSameView) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  Server s({"--serve", style.string(), "--mesh", "builtin:knot", "--size", "96x80"});
  ASSERT_EQ(s.url().rfind("http://127.0.0.1:", 0), 0u) << "first line: " << s.url();
  auto c = s.client();
  auto page = c.Get("/");
  ASSERT_TRUE(page && page->status == 200);
  EXPECT_NE(page->body.find("live.js"), std::string::npos);
  auto js = c.Get("/live.js");
  ASSERT_TRUE(js && js->status == 200);
  EXPECT_NE(js->body.find("stylcLive"), std::string::npos);
  const nlohmann::json st = state(s);
  ASSERT_FALSE(st.is_null());
  EXPECT_TRUE(st["ok"].get<bool>());
  EXPECT_EQ(st["width"], 96);
  ASSERT_EQ(st["lights"].size(), 1u);
  EXPECT_EQ(st["lights"][0]["name"], "key");
  EXPECT_NEAR(st["lights"][0]["azimuth"].get<double>(), 40, 1e-3);
  EXPECT_NEAR(st["lights"][0]["elevation"].get<double>(), 35, 1e-3);
  // Another view, and the light moved, against stylrun's image of the same.
  std::ostringstream q;
  q << "az=75&el=-10&" << light_query("key", 120, 50);
  const std::string bytes = frame(s, q.str());
  ASSERT_EQ(bytes.size(), 96u * 80u * 4u);
  const fs::path ref = dir.path / "ref.png";
  const std::string out = run(std::string(STYLRUN_BIN) + " " + style.string() + " --mesh builtin:knot --size 96x80 --camera 75,-10 --light key=120,50 -o " + ref.string());
  const FrameDiff d = compare_frame(bytes, ref);
  EXPECT_EQ(d.differ, 0) << out;
  EXPECT_GT(d.covered, 96 * 80 / 10);
  EXPECT_NE(frame(s), bytes) << "the camera and light the request names are used";
  // Deflated on request (the page's frames): the same bytes once inflated.
  auto z = c.Get("/frame?deflate=1&" + q.str());
  ASSERT_TRUE(z && z->status == 200);
  EXPECT_EQ(z->get_header_value("X-Stylc-Encoding"), "deflate");
  EXPECT_LT(z->body.size(), bytes.size() / 4);
  std::string inflated(bytes.size(), '\0');
  uLongf size = inflated.size();
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(inflated.data()), &size, reinterpret_cast<const Bytef*>(z->body.data()), z->body.size()), Z_OK);
  EXPECT_EQ(size, bytes.size());
  EXPECT_EQ(inflated, bytes);
}

// Moving a light moves the cast shadows: the shadow pass is drawn again from the light the frame
// names (the G-buffer is not, the camera has not moved), and each frame is stylrun's image with
// that light.
TEST(LiveServer, MovingALightMovesTheShadow) {
  TempDir dir;
  const fs::path style = dir.path / "toon-shadow.yaml";
  fs::copy_file(fs::path(STYLC_SOURCE_DIR) / "styles" / "toon-shadow.yaml", style);
  Server s({"--serve", style.string(), "--mesh", "builtin:knot", "--size", "128x96"});
  ASSERT_EQ(s.url().rfind("http://127.0.0.1:", 0), 0u) << "first line: " << s.url();
  std::vector<std::string> frames;
  for (const float azimuth : {100.0f, -80.0f}) {
    frames.push_back(frame(s, "az=30&el=20&" + light_query("key", azimuth, 20)));
    const fs::path ref = dir.path / ("ref" + std::to_string(frames.size()) + ".png");
    const std::string out = run(std::string(STYLRUN_BIN) + " " + style.string() + " --mesh builtin:knot --size 128x96 --light key=" +
                                std::to_string(azimuth) + ",20 -o " + ref.string());
    const FrameDiff d = compare_frame(frames.back(), ref);
    EXPECT_EQ(d.differ, 0) << "light at azimuth " << azimuth << "\n" << out;
    EXPECT_GT(d.covered, 128 * 96 / 10);
  }
}

TEST(LiveServer, AnEditShowsAndABrokenFileShowsItsDiagnosticsOverTheLastGoodImage) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  Server s({"--serve", style.string(), "--mesh", "builtin:sphere", "--size", "64x64"});
  const nlohmann::json first = state(s);
  ASSERT_FALSE(first.is_null()) << s.url();
  const uint64_t v0 = first["version"].get<uint64_t>();
  const std::string before = frame(s);
  ASSERT_FALSE(before.empty());

  std::string edited = kToon;
  edited.replace(edited.find("#6080c0"), 7, "#c04020");
  save(style, edited);
  const nlohmann::json second = next_state(s, v0);
  ASSERT_FALSE(second.is_null()) << "no new version after the edit";
  EXPECT_TRUE(second["ok"].get<bool>()) << second["diagnostics"];
  const std::string after = frame(s);
  ASSERT_EQ(after.size(), before.size());
  EXPECT_NE(after, before);

  std::string broken = edited;
  broken.replace(broken.find("diffuse(key)"), 12, "diffuse(kee)");
  save(style, broken);
  const nlohmann::json third = next_state(s, second["version"].get<uint64_t>());
  ASSERT_FALSE(third.is_null());
  EXPECT_FALSE(third["ok"].get<bool>());
  EXPECT_TRUE(third["good"].get<bool>());
  const std::string diag = third["diagnostics"].get<std::string>();
  EXPECT_NE(diag.find("toon.yaml:6:"), std::string::npos) << diag;
  EXPECT_NE(diag.find("error"), std::string::npos) << diag;
  EXPECT_EQ(frame(s), after) << "the last good image is still served";

  save(style, kToon);
  const nlohmann::json fixed = next_state(s, third["version"].get<uint64_t>());
  ASSERT_FALSE(fixed.is_null());
  EXPECT_TRUE(fixed["ok"].get<bool>());
  EXPECT_EQ(fixed["diagnostics"], "");
  EXPECT_EQ(frame(s), before);

  // A new shader (the colour edits above only uploaded the atlas): its first frame reuses the
  // G-buffer of the same view, and is still stylrun's image of the edited file.
  std::string shader = kToon;
  shader.replace(shader.find("diffuse(key)"), 12, "invert(diffuse(key))");
  save(style, shader);
  const nlohmann::json fourth = next_state(s, fixed["version"].get<uint64_t>());
  ASSERT_FALSE(fourth.is_null());
  ASSERT_TRUE(fourth["ok"].get<bool>()) << fourth["diagnostics"];
  const std::string inverted = frame(s);
  const fs::path ref = dir.path / "ref.png";
  run(std::string(STYLRUN_BIN) + " " + style.string() + " --mesh builtin:sphere --size 64x64 -o " + ref.string());
  EXPECT_EQ(compare_frame(inverted, ref).differ, 0);  // -1: not stylrun's size
  EXPECT_NE(inverted, before);
}

// quality.surface_scale (issue #31): an edit that sets it draws the mesh smoothed at the scale
// (stylrun's image of the edited file), and removing it brings the mesh's own normals back.
TEST(LiveServer, ASurfaceScaleEditRedrawsTheMeshSmoothed) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  Server s({"--serve", style.string(), "--mesh", "builtin:knot", "--size", "64x64"});
  const nlohmann::json first = state(s);
  ASSERT_FALSE(first.is_null()) << s.url();
  const std::string before = frame(s);
  save(style, kToon + "quality: { surface_scale: 0.2 }\n");
  const nlohmann::json second = next_state(s, first["version"].get<uint64_t>());
  ASSERT_FALSE(second.is_null());
  ASSERT_TRUE(second["ok"].get<bool>()) << second["diagnostics"];
  const std::string smooth = frame(s);
  EXPECT_NE(smooth, before);
  const fs::path ref = dir.path / "ref.png";
  run(std::string(STYLRUN_BIN) + " " + style.string() + " --mesh builtin:knot --size 64x64 -o " + ref.string());
  EXPECT_EQ(compare_frame(smooth, ref).differ, 0);  // -1: not stylrun's size
  save(style, kToon);
  const nlohmann::json third = next_state(s, second["version"].get<uint64_t>());
  ASSERT_FALSE(third.is_null());
  EXPECT_EQ(frame(s), before);
}

TEST(LiveServer, ServesNoFileRefusesOtherHostsAndListensOnLoopbackOnly) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  std::ofstream(dir.path / "secret.txt") << "not for the page\n";
  Server s({"--serve", style.string(), "--size", "32x32"});
  ASSERT_GT(s.port(), 0) << s.url();
  EXPECT_EQ(status_of(s, "/"), 200);
  EXPECT_EQ(status_of(s, "/edit.js"), 200);
  EXPECT_EQ(status_of(s, "/paint.js"), 200);
  EXPECT_EQ(status_of(s, "/edit"), 404);  // edits are POSTs only
  for (const char* path : {"/toon.yaml", "/secret.txt", "/../secret.txt", "/%2e%2e/secret.txt", "/etc/passwd", "/page/../toon.yaml"})
    EXPECT_EQ(status_of(s, path), 404) << path;
  EXPECT_EQ(status_of(s, "/", {{"Host", "evil.example:" + std::to_string(s.port())}}), 403);
  EXPECT_EQ(status_of(s, "/state", {{"Host", "127.0.0.1:1"}}), 403);
  EXPECT_EQ(status_of(s, "/frame?az=abc"), 400);
  EXPECT_EQ(status_of(s, "/frame?light.key=1,2"), 400);
  EXPECT_EQ(status_of(s, "/frame?light.key=0,0,0"), 400);
  EXPECT_EQ(status_of(s, "/state?after=x"), 400);
  // The kernel's tables of listening TCP sockets: this port once, at 127.0.0.1 (0100007F), and
  // not on IPv6.
  char port_hex[8];
  std::snprintf(port_hex, sizeof port_hex, "%04X", s.port());
  auto listening = [&](const char* table) {
    std::vector<std::string> addresses;
    std::ifstream in(table);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, st;
      fields >> slot >> local >> remote >> st;
      const auto colon = local.find(':');
      if (st == "0A" && colon != std::string::npos && local.substr(colon + 1) == port_hex)  // 0A: LISTEN
        addresses.push_back(local.substr(0, colon));
    }
    return addresses;
  };
  EXPECT_EQ(listening("/proc/net/tcp"), std::vector<std::string>{"0100007F"});
  EXPECT_TRUE(listening("/proc/net/tcp6").empty());
}

// The panels of the page: the layer stack, the base parametrizations and the maps, each node as
// its debug view, the atlas; the probe's values come from the CPU reference and agree with the
// frame's pixel.
TEST(LiveServer, PanelsViewsAtlasAndProbeDescribeTheStyle) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  Server s({"--serve", style.string(), "--mesh", "builtin:sphere", "--size", "48x48"});
  auto c = s.client();
  auto r = c.Get("/panels");
  ASSERT_TRUE(r && r->status == 200) << s.url();
  const nlohmann::json p = nlohmann::json::parse(r->body);
  ASSERT_EQ(p["layers"].size(), 1u);
  EXPECT_EQ(p["layers"][0]["color_map"], "bands");
  EXPECT_EQ(p["layers"][0]["blend"], "normal");
  ASSERT_EQ(p["parametrizations"].size(), 1u);
  EXPECT_EQ(p["parametrizations"][0]["label"], "diffuse(key)");
  ASSERT_EQ(p["maps"].size(), 1u);
  EXPECT_EQ(p["maps"][0]["name"], "bands");
  const std::string frame_bytes = frame(s);
  ASSERT_EQ(frame_bytes.size(), 48u * 48u * 4u);
  // The behavior's grey view: the diffuse parametrization itself here.
  auto v = c.Get("/view?node=" + std::to_string(p["layers"][0]["node"].get<int>()) + "&az=30&el=20");
  ASSERT_TRUE(v && v->status == 200);
  ASSERT_EQ(v->body.size(), frame_bytes.size());
  EXPECT_EQ(status_of(s, "/view?node=99999"), 400);
  auto a = c.Get("/atlas");
  ASSERT_TRUE(a && a->status == 200);
  const int aw = std::stoi(a->get_header_value("X-Width")), ah = std::stoi(a->get_header_value("X-Height"));
  EXPECT_EQ(a->body.size(), size_t(aw) * ah * 4);
  // The first covered pixel of the frame, probed.
  size_t at = 0;
  while (at < 48 * 48 && static_cast<unsigned char>(frame_bytes[at * 4 + 3]) != 255) ++at;
  ASSERT_LT(at, 48u * 48u);
  const int x = static_cast<int>(at % 48), y = static_cast<int>(at / 48);
  auto q = c.Get("/probe?x=" + std::to_string(x) + "&y=" + std::to_string(y) + "&az=30&el=20");
  ASSERT_TRUE(q && q->status == 200);
  const nlohmann::json probe = nlohmann::json::parse(q->body);
  EXPECT_TRUE(probe["covered"].get<bool>());
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(probe["color"][ch].get<double>() * 255, static_cast<unsigned char>(frame_bytes[at * 4 + ch]), 1.0) << ch;
  const double behavior = probe["layers"][0]["behavior"].get<double>();
  const double grey = static_cast<unsigned char>(v->body[at * 4]) / 255.0;
  EXPECT_NEAR(behavior, grey, 1.0 / 255) << "the probe and the grey view agree";
  bool found = false;
  for (const auto& n : probe["nodes"]) found = found || (n["label"] == "diffuse(key)" && std::abs(n["value"].get<double>() - behavior) < 1e-12);
  EXPECT_TRUE(found) << probe.dump();
  EXPECT_EQ(status_of(s, "/probe?x=-1&y=0"), 400);
  EXPECT_EQ(status_of(s, "/probe?x=48&y=0"), 400);
}

// A style drawn beyond the silhouette (styles/glow.yaml): its `outside` parametrizations are
// panels whose views hold the distance beyond the object, and a probe there is drawn but not on
// the object, with the frame's colour and alpha.
TEST(LiveServer, ADistanceStylesViewsAndProbeReachBeyondTheSilhouette) {
  TempDir dir;
  const fs::path style = dir.path / "glow.yaml";
  fs::copy_file(fs::path(STYLC_SOURCE_DIR) / "styles" / "glow.yaml", style);
  Server s({"--serve", style.string(), "--mesh", "builtin:sphere", "--size", "96x96"});
  auto c = s.client();
  auto r = c.Get("/panels");
  ASSERT_TRUE(r && r->status == 200) << s.url();
  const nlohmann::json p = nlohmann::json::parse(r->body);
  int outside = -1;
  for (const auto& par : p["parametrizations"])
    if (par["label"] == "outside") outside = par["node"].get<int>();
  ASSERT_GE(outside, 0) << p.dump();
  const std::string frame_bytes = frame(s);
  auto v = c.Get("/view?node=" + std::to_string(outside) + "&az=30&el=20");
  ASSERT_TRUE(v && v->status == 200);
  ASSERT_EQ(v->body.size(), frame_bytes.size());
  // A glow pixel: drawn (alpha above 0, below 1) with the outside view strictly between 0 and 1.
  size_t at = 0;
  auto alpha = [&](size_t i) { return static_cast<unsigned char>(frame_bytes[i * 4 + 3]); };
  auto grey = [&](size_t i) { return static_cast<unsigned char>(v->body[i * 4]); };
  while (at < 96 * 96 && !(alpha(at) > 0 && alpha(at) < 255 && grey(at) > 20 && grey(at) < 235)) ++at;
  ASSERT_LT(at, 96u * 96u) << "no pixel of the glow";
  const int x = static_cast<int>(at % 96), y = static_cast<int>(at / 96);
  auto q = c.Get("/probe?x=" + std::to_string(x) + "&y=" + std::to_string(y) + "&az=30&el=20");
  ASSERT_TRUE(q && q->status == 200);
  const nlohmann::json probe = nlohmann::json::parse(q->body);
  EXPECT_TRUE(probe["covered"].get<bool>()) << probe.dump();
  EXPECT_FALSE(probe["object"].get<bool>()) << probe.dump();
  for (int ch = 0; ch < 4; ++ch)
    EXPECT_NEAR(probe["color"][ch].get<double>() * 255, static_cast<unsigned char>(frame_bytes[at * 4 + ch]), 1.0) << ch;
  const double value = probe["nodes"][outside]["value"].get<double>();
  EXPECT_GT(value, 0.0);
  EXPECT_LT(value, 1.0);
  EXPECT_NEAR(value, grey(at) / 255.0, 1.0 / 255) << "the probe and the outside view agree";
  // On the object the same node is 0 and the probe says so.
  size_t in = 0;
  while (in < 96 * 96 && alpha(in) != 255) ++in;
  ASSERT_LT(in, 96u * 96u);
  auto o = c.Get("/probe?x=" + std::to_string(in % 96) + "&y=" + std::to_string(in / 96) + "&az=30&el=20");
  ASSERT_TRUE(o && o->status == 200);
  const nlohmann::json on = nlohmann::json::parse(o->body);
  EXPECT_TRUE(on["object"].get<bool>());
  EXPECT_EQ(on["nodes"][outside]["value"].get<double>(), 0.0);
}

TEST(LiveServer, BadArgumentsAreUsageErrors) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  for (const std::string& args : {std::string("--serve"), "--serve " + style.string() + " -o x.png",
                                  "--serve " + style.string() + " --port 0", style.string() + " --port 8080 -o x.png",
                                  "--serve " + style.string() + " --size 2048x512"}) {
    const std::string out = run(std::string(STYLRUN_BIN) + " " + args + "; echo status=$?");
    EXPECT_NE(out.find("status=2"), std::string::npos) << args << ": " << out;
  }
}

// The page's edits over HTTP: /source names the text, /edit writes one typed value into it and
// the loop shows it; an edit on a text the file no longer holds, a malformed one and one sent by
// another site are refused, and the file keeps every byte.
TEST(LiveServer, EditsAreWrittenOnlyFromThisPageOnTheTextItRead) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  const std::string commented = "# my toon\n" + kToon;
  save(style, commented);
  Server s({"--serve", style.string(), "--size", "32x32"});
  ASSERT_GT(s.port(), 0) << s.url();
  auto c = s.client();
  auto source = c.Get("/source");
  ASSERT_TRUE(source && source->status == 200);
  const auto outline = nlohmann::json::parse(source->body);
  EXPECT_EQ(outline["layers"][0]["name"], "layer1");
  EXPECT_EQ(outline["maps"][0]["stops"][1]["position"], 0.55);
  const std::string base = outline["base"];
  const uint64_t v0 = state(s)["version"];
  const std::string before = frame(s);
  auto post = [&](const std::string& body, const httplib::Headers& headers = {}, const char* type = "application/json") {
    auto r = c.Post("/edit", headers, body, type);
    return r ? std::pair{r->status, r->body} : std::pair{-1, std::string()};
  };
  auto read = [&] {
    std::ifstream in(style, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string edit = R"({"base":")" + base + R"(","op":"set","path":["maps","bands","stops",1,1],"value":{"color":"#c04020"}})";
  // Another site's page: a form or text/plain needs no preflight, and its Origin is its own.
  EXPECT_EQ(post(edit, {}, "text/plain").first, 403);
  EXPECT_EQ(post(edit, {{"Origin", "http://evil.example"}}).first, 403);
  EXPECT_EQ(read(), commented);
  auto [status, body] = post(R"({"base":")" + base + R"(","op":"set","path":["layers",0,"blend"],"value":{"word":"add\nstylc: 2"}})");
  EXPECT_EQ(status, 400);
  EXPECT_NE(body.find("a word is"), std::string::npos) << body;
  EXPECT_EQ(post("{not json").first, 400);
  EXPECT_EQ(read(), commented);
  // The edit: one value's text, the comment kept; the loop shows it.
  std::tie(status, body) = post(edit, {{"Origin", "http://127.0.0.1:" + std::to_string(s.port())}});
  ASSERT_EQ(status, 200) << body;
  std::string expected = commented;
  expected.replace(expected.find("'#6080c0'"), 9, "\"#c04020\"");
  EXPECT_EQ(read(), expected);
  const auto next = next_state(s, v0);
  ASSERT_FALSE(next.is_null());
  EXPECT_TRUE(next["ok"]) << next["diagnostics"];
  EXPECT_NE(frame(s), before);
  // The same base again: the file is no longer that text.
  std::tie(status, body) = post(edit);
  EXPECT_EQ(status, 409);
  EXPECT_NE(body.find("changed since the page read it"), std::string::npos) << body;
  EXPECT_EQ(read(), expected);
  // A painting to fit: only from this page, at the image's size, with something painted.
  const std::string fit = "/fit?az=30&el=20&base=" + nlohmann::json::parse(c.Get("/source")->body)["base"].get<std::string>();
  const std::string blank(32 * 32 * 4, '\0');
  auto post_fit = [&](const std::string& bytes, const char* type) {
    auto r = c.Post(fit, bytes, type);
    return r ? std::pair{r->status, r->body} : std::pair{-1, std::string()};
  };
  EXPECT_EQ(post_fit(blank, "text/plain").first, 403);
  EXPECT_EQ(post_fit(blank.substr(4), "application/octet-stream").first, 400);
  std::tie(status, body) = post_fit(blank, "application/octet-stream");
  EXPECT_EQ(status, 400);
  // stylfit's own message, about the page's strokes (not the temporary file they were in).
  EXPECT_NE(body.find("the page's strokes: error: no painted pixel"), std::string::npos) << body;
  EXPECT_EQ(read(), expected);
  EXPECT_FALSE(fs::exists(style.string() + "~"));
}
