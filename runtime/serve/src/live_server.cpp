#include "stylrun/live_server.h"

#include <httplib.h>
#include <malloc.h>
#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <span>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "page_files.h"
#include "http_connections.h"
#include "page_fit.h"
#include "request_guard.h"
#include "signal_cleanup.h"
#include "style_file_edits.h"
#include "stylc/compiler.h"
#include "stylrun/context.h"
#include "stylrun/error.h"
#include "stylrun/gpu_mesh.h"
#include "stylrun/mesh_smoothing.h"
#include "stylrun/pixel_format.h"
#include "stylrun/style_plan.h"
#include "stylrun/style_renderer.h"
#include "stylrun/validation.h"

namespace stylrun {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kLongPoll = std::chrono::seconds(10);  // /state?after=V waits at most this long

// What the watcher compares: a file's modification time, size and inode (a missing file is a
// state too). The inode tells a save by rename from the last one even when both fall in one tick
// of the file system's clock (4 ms here) with the same size.
struct Stamp {
  std::string path;
  struct timespec time {};
  off_t size = 0;
  dev_t device = 0;
  ino_t inode = 0;
  bool exists = false;
  bool operator==(const Stamp& o) const {
    return path == o.path && time.tv_sec == o.time.tv_sec && time.tv_nsec == o.time.tv_nsec && size == o.size &&
           device == o.device && inode == o.inode && exists == o.exists;
  }
};

Stamp stamp(const std::string& path) {
  Stamp s;
  s.path = path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return s;
  s.time = st.st_mtim;
  s.size = st.st_size;
  s.device = st.st_dev;
  s.inode = st.st_ino;
  s.exists = true;
  return s;
}

// Whether two plans run the same code on the same bindings, so that only the atlas's texels (and
// the defaults of lights and params, read at each render) can differ: a map edit.
bool same_code(const StylePlan& a, const StylePlan& b) {
  if (a.forward != b.forward || a.gbuffer.bits() != b.gbuffer.bits() || a.uniform_size != b.uniform_size ||
      a.uniforms.size() != b.uniforms.size() || a.passes.size() != b.passes.size() || a.light_names != b.light_names ||
      a.atlas.width != b.atlas.width || a.atlas.height != b.atlas.height || a.atlas.channels != b.atlas.channels ||
      a.atlas_format != b.atlas_format || a.surface_scale != b.surface_scale)
    return false;
  for (size_t i = 0; i < a.uniforms.size(); ++i) {
    const UniformMember &x = a.uniforms[i], &y = b.uniforms[i];
    if (x.name != y.name || x.semantic != y.semantic || x.offset != y.offset || x.size != y.size || x.light != y.light ||
        x.param != y.param)
      return false;
  }
  for (size_t i = 0; i < a.passes.size(); ++i) {
    const PassPlan &x = a.passes[i], &y = b.passes[i];
    if (x.name != y.name || x.role != y.role || x.mesh != y.mesh || x.back_faces != y.back_faces ||
        x.varyings != y.varyings || x.half_resolution != y.half_resolution || x.fragment_spirv != y.fragment_spirv ||
        x.inputs != y.inputs || x.outputs != y.outputs)
      return false;
  }
  return true;
}

// Whether two views put the mesh at the same pixels (the lights do not matter to a G-buffer).
bool same_camera(const OrbitParams& a, const OrbitParams& b) {
  return a.azimuth_deg == b.azimuth_deg && a.elevation_deg == b.elevation_deg && a.distance == b.distance &&
         a.fov_y_deg == b.fov_y_deg && a.framing_margin == b.framing_margin;
}

// A light's world direction as azimuth and elevation in degrees (y up, azimuth from +z toward +x),
// the page's handles.
nlohmann::json light_json(const std::string& name, const glm::vec3& d) {
  const float el = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
  const float az = glm::degrees(std::atan2(d.x, d.z));
  return {{"name", name}, {"direction", {d.x, d.y, d.z}}, {"azimuth", az}, {"elevation", el}};
}

class LiveServer {
 public:
  explicit LiveServer(const LiveOptions& o) : o_(o) {
    mesh_ = load_mesh(o.mesh, o.mesh_options);
    bounds_ = bounding_sphere(mesh_);
    ContextOptions copts;
    copts.device = o.device;
    ctx_ = std::make_unique<Context>(copts);
    gpu_mesh_ = std::make_unique<GpuMesh>(*ctx_, mesh_);
    view_.orbit.azimuth_deg = 30;  // stylrun's default camera
    view_.orbit.elevation_deg = 20;
    recompile(0);
  }

  void run(const std::function<void(const std::string&)>& ready) {
    live::BoundedServer svr;
    svr.set_default_headers(live::guard_headers());
    svr.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      return live::allowed(req, res, port_) ? httplib::Server::HandlerResponse::Unhandled : httplib::Server::HandlerResponse::Handled;
    });
    svr.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(live_page::kIndexHtml, "text/html"); });
    svr.Get("/live.js", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(live_page::kLiveJs, "text/javascript");
    });
    svr.Get("/edit.js", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(live_page::kEditJs, "text/javascript");
    });
    svr.Get("/paint.js", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(live_page::kPaintJs, "text/javascript");
    });
    svr.Get("/state", [this](const httplib::Request& req, httplib::Response& res) { state(req, res); });
    svr.Get("/frame", [this](const httplib::Request& req, httplib::Response& res) { frame(req, res); });
    svr.Get("/panels", [this](const httplib::Request&, httplib::Response& res) { panels(res); });
    svr.Get("/view", [this](const httplib::Request& req, httplib::Response& res) { node_view(req, res); });
    svr.Get("/atlas", [this](const httplib::Request&, httplib::Response& res) { atlas(res); });
    svr.Get("/probe", [this](const httplib::Request& req, httplib::Response& res) { probe(req, res); });
    // The page's edits (style_file_edits.h): the outline it edits, and one edit per POST.
    svr.Get("/source", [this](const httplib::Request&, httplib::Response& res) { answer(res, live::style_source(o_.style)); });
    // The largest body is a painting (RGBA8 at the image's size); an edit is at most 64 KiB.
    constexpr size_t kMaxEdit = 1 << 16;
    svr.set_payload_max_length(std::max<size_t>(kMaxEdit, size_t{o_.width} * o_.height * 4));
    svr.Post("/edit", [this](const httplib::Request& req, httplib::Response& res) {
      if (!live::from_this_page(req, res, port_, "application/json")) return;
      if (req.body.size() > kMaxEdit) return answer(res, {413, {{"error", "an edit is at most 64 KiB"}}});
      answer(res, live::edit_style_file(o_.style, req.body));
    });
    // Strokes painted over the page's image of the request's view, fitted by stylfit into a style
    // that replaces the file (page_fit.h). The fit runs while the page goes on drawing frames.
    svr.Post("/fit", [this](const httplib::Request& req, httplib::Response& res) {
      if (!live::from_this_page(req, res, port_, "application/octet-stream")) return;
      // One fit runs, two more may wait for it; each waiting holds a thread of the server.
      const live::Slot slot(fits_);
      if (!slot) return answer(res, {503, {{"error", "a fit is running and two more are waiting: try again when they are done"}}});
      if (o_.mesh_options.missing_normals != MissingNormals::standard)
        return answer(res, {400, {{"error", "painting draws the mesh with its standard normals: serve it without --normals"}}});
      if (req.body.size() != size_t{o_.width} * o_.height * 4)
        return answer(res, {400, {{"error", "the painting is " + std::to_string(o_.width) + "x" + std::to_string(o_.height) +
                                                 " RGBA8 pixels, row 0 at the top"}}});
      std::optional<FrameUniforms> frame;
      with_view(req, res, [&](uint64_t, const FrameUniforms& f) { frame = f; });
      if (!frame) return;  // the view's error is in res
      FloatImage painting(o_.width, o_.height, 4);
      for (size_t i = 0; i < req.body.size(); ++i) painting.pixels[i] = static_cast<unsigned char>(req.body[i]) / 255.0f;
      answer(res, live::fit_painting(o_.style, req.get_param_value("base"), o_.mesh, *frame, painting));
    });
    // The running fit's stage, polled by the page while its POST /fit waits (page_fit.h).
    svr.Get("/fit-progress", [](const httplib::Request&, httplib::Response& res) { answer(res, {200, live::fit_progress()}); });
    svr.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (res.body.empty()) res.set_content(std::to_string(res.status) + "\n", "text/plain");
    });
    port_ = o_.port > 0 ? (svr.bind_to_port("127.0.0.1", o_.port) ? o_.port : -1) : svr.bind_to_any_port("127.0.0.1");
    if (port_ <= 0) throw Error("cannot listen on 127.0.0.1" + (o_.port > 0 ? ":" + std::to_string(o_.port) : std::string()));
    svr.widen_backlog();
    std::thread watcher([this] { watch(); });
    std::thread compiler([this] { compile_latest(); });
    ready("http://127.0.0.1:" + std::to_string(port_) + "/");
    svr.listen_after_bind();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wanted_changed_.notify_all();
    watcher.join();
    compiler.join();
  }

 private:
  // JSON as text, whatever bytes its strings hold: a style file that is not UTF-8 reaches the
  // diagnostics (the compiler's excerpt of the line) and the outline, and is still answered (each
  // invalid byte as U+FFFD), never a 500.
  static std::string json_text(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

  static void answer(httplib::Response& res, const live::EditAnswer& a) {
    res.status = a.status;
    res.set_header("Cache-Control", "no-store");
    res.set_content(json_text(a.body), "application/json");
  }

  // Compiles the style and, when it compiles, makes its renderer; a style with errors keeps the
  // last good renderer and publishes its diagnostics. Either way the version moves on, unless the
  // watcher saw a newer change (`wanted_` past `wanted`) meanwhile: then the result is dropped,
  // and the compile of the newer text follows.
  void recompile(uint64_t wanted) {
    stylc::CompileOptions co;
    co.style_path = o_.style;
    co.quality.settings = o_.quality;
    co.target = "spirv";
    co.output_path = fs::path(o_.style).stem().string() + ".spv";
    // The stamps are taken before reading, so a write during the compile triggers another one.
    std::vector<Stamp> stamps = {stamp(o_.style)};
    const auto t0 = Clock::now();
    stylc::CompileResult r = stylc::compile(co);
    const auto t1 = Clock::now();
    std::unique_ptr<StylePlan> plan;
    std::unique_ptr<StyleRenderer> renderer;
    std::unique_ptr<GpuMesh> mesh;  // the mesh at the new style's surface_scale, where that changed
    std::unique_ptr<stylc::CompileResult> compiled;  // kept for the panels and the probe
    bool atlas_only = false;  // the same code as the current renderer's: only the atlas is uploaded
    std::string diagnostics = r.diagnostics_text;
    if (r.ok) {
      for (const std::string& d : r.dependencies)
        if (d != o_.style) stamps.push_back(stamp(d));
      try {
        plan = std::make_unique<StylePlan>(plan_from(r));
        compiled = std::make_unique<stylc::CompileResult>(std::move(r));
        std::lock_guard<std::mutex> gpu(gpu_);
        atlas_only = renderer_ && same_code(*plan_, *plan);
        // Otherwise the last renderer's G-buffer where it has this style's channels: an edit that
        // keeps them (most shader edits) then draws no mesh for its first frame.
        if (!atlas_only && plan->surface_scale != mesh_scale_) {
          Mesh m = mesh_;
          apply_surface_scale(m, plan->surface_scale);
          mesh = std::make_unique<GpuMesh>(*ctx_, m);
        }
        if (!atlas_only)
          renderer = std::make_unique<StyleRenderer>(*ctx_, *plan, VkExtent2D{o_.width, o_.height}, RowOrder::down,
                                                     GBufferPrecision::manifest, renderer_ ? renderer_->shared_gbuffer() : nullptr);
      } catch (const std::exception& e) {
        diagnostics += std::string("stylrun: error: ") + e.what() + "\n";
        plan.reset();
        renderer.reset();
      }
    } else {
      // Until it compiles, the images of the last good compile are still watched.
      std::lock_guard<std::mutex> lock(mutex_);
      for (const Stamp& s : stamps_)
        if (s.path != o_.style) stamps.push_back(stamp(s.path));
    }
    const auto t2 = Clock::now();
    std::lock_guard<std::mutex> gpu(gpu_);
    std::lock_guard<std::mutex> lock(mutex_);
    if (wanted_ != wanted) return;
    compiling_ = false;
    compile_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
    renderer_ms_ = std::chrono::duration<double, std::milli>(t2 - t1).count();
    stamps_ = std::move(stamps);
    ok_ = renderer != nullptr || atlas_only;
    diagnostics_ = diagnostics;
    if (atlas_only) {
      // The renderer refers to *plan_: the new plan takes its place, at the same address.
      *plan_ = std::move(*plan);
      try {
        renderer_->reload_atlas();
      } catch (const std::exception& e) {
        ok_ = false;
        diagnostics_ += std::string("stylrun: error: ") + e.what() + "\n";
      }
      compiled_ = std::move(compiled);
    } else if (renderer) {
      compiled_ = std::move(compiled);
      if (!renderer_ || renderer->shared_gbuffer() != renderer_->shared_gbuffer()) gbuffer_view_.reset();
      if (mesh) {  // other normals: the G-buffer is drawn again
        gpu_mesh_ = std::move(mesh);
        mesh_scale_ = plan->surface_scale;
        gbuffer_view_.reset();
      }
      renderer_.reset();  // before the plan it refers to
      plan_ = std::move(plan);
      renderer_ = std::move(renderer);
    }
    ++version_;
    changed_.notify_all();
  }

  // The watcher only notices changes: a compile, however long, runs in compile_latest(), and a
  // change during it is noticed at once.
  void watch() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(o_.poll_ms));
      std::unique_lock<std::mutex> lock(mutex_);
      std::vector<Stamp> now;
      for (const Stamp& s : stamps_) now.push_back(stamp(s.path));
      if (now == stamps_) continue;
      // A style file gone from its name is most often a save under way (the page's own moves it
      // aside for microseconds, some editors delete and write): it is looked at again once.
      if (!now[0].exists && stamps_[0].exists && !missing_once_) {
        missing_once_ = true;
        continue;
      }
      missing_once_ = false;
      stamps_ = std::move(now);
      ++wanted_;
      compiling_ = true;
      lock.unlock();
      wanted_changed_.notify_one();
    }
  }

  // Compiles the latest change the watcher saw, one compile at a time.
  void compile_latest() {
    uint64_t done = 0;
    for (;;) {
      uint64_t wanted = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wanted_changed_.wait(lock, [&] { return wanted_ > done || stop_; });
        if (stop_) return;
        wanted = wanted_;
      }
      recompile(wanted);
      done = wanted;
    }
  }

  nlohmann::json state_json() const {
    nlohmann::json lights = nlohmann::json::array();
    if (plan_)
      for (const auto& [name, d] : world_lights(*plan_, ViewSettings{})) lights.push_back(light_json(name, d));
    return {{"version", version_},
            {"ok", ok_},
            {"good", renderer_ != nullptr},
            {"compiling", compiling_},
            {"diagnostics", diagnostics_},
            {"style", fs::path(o_.style).filename().string()},
            {"width", o_.width},
            {"height", o_.height},
            {"lights", lights},
            {"camera", {{"azimuth", view_.orbit.azimuth_deg}, {"elevation", view_.orbit.elevation_deg}}},
            // Where the last change's time went, in ms: the compile, and making its renderer.
            {"timings", {{"compile", compile_ms_}, {"renderer", renderer_ms_}}}};
  }

  void state(const httplib::Request& req, httplib::Response& res) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (req.has_param("after")) {
      uint64_t after = 0;
      try {
        after = std::stoull(req.get_param_value("after"));
      } catch (const std::exception&) {
        res.status = 400;
        res.set_content("after: a version number\n", "text/plain");
        return;
      }
      // A few wait at once (each holds one of the server's threads); the others are told to
      // come back (the page does, a second later).
      const live::Slot slot(long_polls_);
      if (!slot) {
        res.status = 503;
        res.set_header("Retry-After", "1");
        res.set_content("too many long polls waiting: try again\n", "text/plain");
        return;
      }
      changed_.wait_for(lock, kLongPoll, [&] { return version_ > after || stop_; });
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(json_text(state_json()), "application/json");
  }

  // A query number, or the fallback; nullopt (a 400) for anything that is not a finite number.
  static std::optional<float> number(const httplib::Request& req, const char* key, float fallback) {
    if (!req.has_param(key)) return fallback;
    try {
      size_t used = 0;
      const std::string v = req.get_param_value(key);
      const float f = std::stof(v, &used);
      if (used != v.size() || !std::isfinite(f)) return std::nullopt;
      return f;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }

  // The view a request names (az, el in degrees; light.NAME=x,y,z world directions), or nullopt
  // with a 400 in res.
  static std::optional<ViewSettings> request_view(const httplib::Request& req, httplib::Response& res) {
    ViewSettings view;
    const auto az = number(req, "az", 30), el = number(req, "el", 20);
    if (!az || !el) {
      res.status = 400;
      res.set_content("az, el: numbers (degrees)\n", "text/plain");
      return std::nullopt;
    }
    view.orbit.azimuth_deg = *az;
    view.orbit.elevation_deg = std::clamp(*el, -89.0f, 89.0f);
    for (const auto& [key, value] : req.params) {
      if (key.rfind("light.", 0) != 0) continue;
      float x = 0, y = 0, z = 0;
      char tail = 0;
      if (std::sscanf(value.c_str(), "%f,%f,%f%c", &x, &y, &z, &tail) != 3 || !std::isfinite(x + y + z) ||
          !(x * x + y * y + z * z > 1e-12f)) {
        res.status = 400;
        res.set_content(key + ": a direction x,y,z\n", "text/plain");
        return std::nullopt;
      }
      view.light_overrides[key.substr(6)] = glm::normalize(glm::vec3(x, y, z));
    }
    return view;
  }

  // Renders the current good style from `view` (gpu_ held); the G-buffer only where the camera
  // moved. False, with a 409, before the style has ever compiled.
  bool render_view(const ViewSettings& view, httplib::Response& res, uint64_t& version, FrameUniforms& frame) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!renderer_) {
        res.status = 409;
        res.set_content("the style has not compiled yet\n", "text/plain");
        return false;
      }
      version = version_;
      view_ = view;
    }
    const bool draw = !gbuffer_view_ || !same_camera(*gbuffer_view_, view.orbit);
    frame = renderer_->render(*gpu_mesh_, bounds_, view, draw);
    gbuffer_view_ = view.orbit;
    return true;
  }

  // zlib's deflate (RFC 1950) of a frame, for a page that asks (`deflate=1`) and inflates it with
  // the browser's DecompressionStream: fewer bytes through the browser's processes. Level 1: a
  // 512x512 frame of bands and background goes from 1 MiB to about 60 KiB in 3 ms (run-length
  // matching alone kept 430 KiB, and took longer).
  static std::optional<std::string> deflated(const std::string& bytes) {
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return std::nullopt;
    std::string out(deflateBound(&z, bytes.size()), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int done = deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    if (done != Z_STREAM_END) return std::nullopt;
    return out;
  }

  // RGBA floats as an RGBA8 target stores them, by the runtime's own encoder (stylrun -o's too).
  static std::string rgba8(const FloatImage& img) {
    std::string bytes(img.pixels.size(), '\0');
    encode_texels(pixel_format_info(VK_FORMAT_R8G8B8A8_UNORM), img.pixels,
                  std::span<std::byte>(reinterpret_cast<std::byte*>(bytes.data()), bytes.size()));
    return bytes;
  }

  // The frame, view and probe routes: the request's view rendered, then `answer(version,
  // uniforms)` with the GPU held; an exception is a 500 with its message.
  template <class Answer>
  void with_view(const httplib::Request& req, httplib::Response& res, Answer answer) {
    const auto view = request_view(req, res);
    if (!view) return;
    std::lock_guard<std::mutex> gpu(gpu_);
    uint64_t version = 0;
    FrameUniforms frame_uniforms;
    try {
      if (render_view(*view, res, version, frame_uniforms)) answer(version, frame_uniforms);
    } catch (const std::exception& e) {
      res.status = 500;
      res.set_content(std::string("stylrun: error: ") + e.what() + "\n", "text/plain");
    }
  }

  void frame(const httplib::Request& req, httplib::Response& res) {
    const auto t0 = Clock::now();
    with_view(req, res, [&](uint64_t version, const FrameUniforms&) {
      const auto rendered = Clock::now();
      const FloatImage color = renderer_->color();
      const auto read = Clock::now();
      std::string bytes = rgba8(color);
      if (req.get_param_value("deflate") == "1") {
        auto z = deflated(bytes);
        if (!z) throw Error("cannot deflate the frame");
        bytes = std::move(*z);
        res.set_header("X-Stylc-Encoding", "deflate");
      }
      const auto encoded = Clock::now();
      auto ms = [](Clock::time_point a, Clock::time_point b) { return std::to_string(std::chrono::duration<double, std::milli>(b - a).count()); };
      res.set_header("X-Stylc-Version", std::to_string(version));
      res.set_header("X-Stylc-Render-Ms", ms(t0, encoded));
      // Where that went (the W3C Server Timing header; the page's and the benchmark's breakdown).
      res.set_header("Server-Timing", "render;dur=" + ms(t0, rendered) + ", read;dur=" + ms(rendered, read) +
                                          ", encode;dur=" + ms(read, encoded));
      res.set_header("Cache-Control", "no-store");
      res.set_content(std::move(bytes), "application/octet-stream");
    });
  }

  // What the page shows beside the image (RR-9225 fig. 10): each layer (its behavior's node, its
  // blend, opacity and colour map), each base parametrization and noise, and each map's atlas row.
  void panels(httplib::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!compiled_) {
      res.status = 409;
      res.set_content("the style has not compiled yet\n", "text/plain");
      return;
    }
    const stylc::ir::Module& m = compiled_->module;
    nlohmann::json layers = nlohmann::json::array(), params = nlohmann::json::array(), maps = nlohmann::json::array();
    for (const stylc::ir::Layer& l : m.layers)
      layers.push_back({{"name", l.name}, {"node", l.behavior}, {"blend", stylc::blend_name(l.blend)}, {"opacity", l.opacity},
                        {"enabled", l.enabled}, {"color_map", l.color_map >= 0 ? nlohmann::json(m.maps[l.color_map].name) : nullptr}});
    for (stylc::ir::NodeId id = 0; id < m.nodes.size(); ++id)
      if (stylc::ir::op_info(m.nodes[id].op).parametrization || m.nodes[id].noise().valid())
        params.push_back({{"node", id}, {"label", node_label(m, id)}});
    nlohmann::json atlas = nullptr;
    if (const auto& a = compiled_->atlas) {
      atlas = {{"width", a->width}, {"height", a->height}};
      for (const stylc::AtlasRow& r : a->rows)
        maps.push_back({{"name", m.maps[r.map].name}, {"row", r.row}, {"resolution", r.resolution},
                        {"kind", r.kind == stylc::MapKind::Color ? "color" : "value"}});
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(json_text(nlohmann::json{{"version", version_}, {"layers", layers}, {"parametrizations", params}, {"maps", maps},
                                   {"atlas", atlas}}),
                    "application/json");
  }

  static std::string node_label(const stylc::ir::Module& m, stylc::ir::NodeId id) {
    const stylc::ir::Node& n = m.nodes[id];
    std::string s = stylc::ir::op_name(n.op);
    if (n.light().valid()) s += "(" + m.light(n.light()).name + ")";
    if (n.noise().valid()) s += " " + m.noise(n.noise()).name;
    return s;
  }

  // One node's value as a grey image from the request's view (the debug view `stylrun
  // --debug-views` writes), RGBA8 like a frame.
  void node_view(const httplib::Request& req, httplib::Response& res) {
    with_view(req, res, [&](uint64_t version, const FrameUniforms&) {
      size_t node = 0;
      try {
        node = std::stoul(req.get_param_value("node"));
      } catch (const std::exception&) {
        node = SIZE_MAX;
      }
      if (node >= compiled_->module.nodes.size()) {
        res.status = 400;
        res.set_content("node: a node number of the current style\n", "text/plain");
        return;
      }
      std::string error;
      const auto spirv = stylc::compile_debug_view(*compiled_, static_cast<stylc::ir::NodeId>(node), error);
      if (!spirv) throw Error(error);
      const FloatImage img = renderer_->run_with(*spirv, "node " + std::to_string(node));
      res.set_header("X-Stylc-Version", std::to_string(version));
      res.set_header("Cache-Control", "no-store");
      res.set_content(rgba8(img), "application/octet-stream");
    });
  }

  // The map atlas as the style pass samples it: RGBA8, its size in X-Width and X-Height.
  void atlas(httplib::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!plan_ || plan_->atlas.width == 0) {
      res.status = 404;
      res.set_content("this style has no map\n", "text/plain");
      return;
    }
    const FloatImage& a = plan_->atlas;  // RGBA, as the texture holds it
    res.set_header("X-Width", std::to_string(a.width));
    res.set_header("X-Height", std::to_string(a.height));
    res.set_header("Cache-Control", "no-store");
    res.set_content(rgba8(a), "application/octet-stream");
  }

  // Every node's value at one pixel of the request's view, from the CPU reference (double
  // precision) on the G-buffer the GPU drew: what the probe shows.
  void probe(const httplib::Request& req, httplib::Response& res) {
    long x = -1, y = -1;
    try {
      x = std::stol(req.get_param_value("x"));
      y = std::stol(req.get_param_value("y"));
    } catch (const std::exception&) {
    }
    if (x < 0 || y < 0 || x >= static_cast<long>(o_.width) || y >= static_cast<long>(o_.height)) {
      res.status = 400;
      res.set_content("x, y: a pixel of the image\n", "text/plain");
      return;
    }
    with_view(req, res, [&](uint64_t version, const FrameUniforms& frame_uniforms) {
      const stylc::CompileResult& c = *compiled_;
      GBufferImages g = read_gbuffer(renderer_->gbuffer());
      read_shadow_maps(*renderer_, c.style, g);
      // One pixel's evaluation: every node's value over the whole image was 8 bytes a node and
      // pixel (2 GB for a style of 877 nodes at 512x512), with the GPU held.
      ReferenceOptions drawn;
      drawn.region = drawn_region(*renderer_);  // the distance floods see no seed outside it
      const ReferencePixel ref = evaluate_reference_pixel(c, g, reference_uniforms(c.style, frame_uniforms), static_cast<int>(x),
                                                          static_cast<int>(y), drawn);
      nlohmann::json nodes = nlohmann::json::array(), layers = nlohmann::json::array();
      for (stylc::ir::NodeId id = 0; id < c.module.nodes.size(); ++id)
        nodes.push_back({{"node", id}, {"label", node_label(c.module, id)}, {"value", ref.nodes[id]}});
      for (size_t i = 0; i < c.module.layers.size(); ++i)
        layers.push_back({{"name", c.module.layers[i].name}, {"behavior", ref.behaviors[i]}});
      res.set_header("Cache-Control", "no-store");
      res.set_content(json_text({{"version", version},
                                 {"x", x},
                                 {"y", y},
                                 {"covered", ref.covered},
                                 // Drawn beyond the silhouette (a layer's extend) is covered, not on the object.
                                 {"object", g.covered(static_cast<int>(x), static_cast<int>(y))},
                                 {"color", ref.color},
                                 {"layers", layers},
                                 {"nodes", nodes}}),
                      "application/json");
    });
  }

  LiveOptions o_;
  std::unique_ptr<Context> ctx_;
  Mesh mesh_;                 // as loaded; gpu_mesh_ holds it at mesh_scale_ (a style's surface_scale)
  std::unique_ptr<GpuMesh> gpu_mesh_;
  double mesh_scale_ = 0;
  BoundingSphere bounds_;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  // gpu_ serializes the Vulkan work (a render, a new renderer); mutex_ guards the state below.
  // Order: gpu_ before mutex_.
  std::mutex gpu_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  live::Slots long_polls_{8};
  live::Slots fits_{3};
  uint64_t version_ = 0;
  // The watcher's count of changes seen, and whether the latest one is still being compiled.
  uint64_t wanted_ = 0;
  bool compiling_ = false;
  bool missing_once_ = false;  // the watcher's: the style file was missing at its last look
  std::condition_variable wanted_changed_;
  double compile_ms_ = 0, renderer_ms_ = 0;
  bool ok_ = false;
  std::string diagnostics_;
  std::vector<Stamp> stamps_;
  std::unique_ptr<StylePlan> plan_;
  std::unique_ptr<StyleRenderer> renderer_;
  std::unique_ptr<stylc::CompileResult> compiled_;  // the good compile behind plan_
  ViewSettings view_;
  std::optional<OrbitParams> gbuffer_view_;  // the camera the (shared) G-buffer holds; gpu_ guards it
};

}  // namespace

void serve_live(const LiveOptions& options, const std::function<void(const std::string& url)>& ready) {
#ifdef __GLIBC__
  // Each frame allocates megabytes (the float image, its bytes), on whichever of httplib's
  // threads answers. By default glibc maps blocks that large afresh and gives them back when they
  // are freed, and every first touch of a 4 KiB page of fresh memory is a page fault: in a VM
  // that was a third of a 512x512 frame's time on the server. Kept in the heap and never given
  // back, the memory of one frame is the next one's (at the cost of keeping the largest frame's,
  // or probe's, memory until the server stops).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1024 << 20);
  mallopt(M_ARENA_MAX, 2);
#endif
  // Before any thread starts (Vulkan's, the server's): they all inherit the blocked signals.
  live::handle_termination_signals();
  LiveServer server(options);
  server.run(ready);
}

}  // namespace stylrun
