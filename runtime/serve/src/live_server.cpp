#include "stylrun/live_server.h"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "page_files.h"
#include "stylc/compiler.h"
#include "stylrun/context.h"
#include "stylrun/error.h"
#include "stylrun/gpu_mesh.h"
#include "stylrun/style_plan.h"
#include "stylrun/style_renderer.h"

namespace stylrun {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kLongPoll = std::chrono::seconds(10);  // /state?after=V waits at most this long

// What the watcher compares: a file's modification time and size (a missing file is a state too).
struct Stamp {
  std::string path;
  fs::file_time_type time{};
  std::uintmax_t size = 0;
  bool exists = false;
  bool operator==(const Stamp& o) const { return path == o.path && time == o.time && size == o.size && exists == o.exists; }
};

Stamp stamp(const std::string& path) {
  Stamp s;
  s.path = path;
  std::error_code ec;
  s.time = fs::last_write_time(path, ec);
  if (ec) return s;
  s.size = fs::file_size(path, ec);
  s.exists = !ec;
  return s;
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
    const Mesh mesh = load_mesh(o.mesh, o.mesh_options);
    bounds_ = bounding_sphere(mesh);
    ContextOptions copts;
    copts.device = o.device;
    ctx_ = std::make_unique<Context>(copts);
    gpu_mesh_ = std::make_unique<GpuMesh>(*ctx_, mesh);
    view_.orbit.azimuth_deg = 30;  // stylrun's default camera
    view_.orbit.elevation_deg = 20;
    recompile();
  }

  void run(const std::function<void(const std::string&)>& ready) {
    httplib::Server svr;
    svr.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      // Only this server's own origin: a page elsewhere that rebinds its name to 127.0.0.1 sends
      // its own Host and is refused.
      const std::string host = req.get_header_value("Host");
      if (host != "127.0.0.1:" + std::to_string(port_) && host != "localhost:" + std::to_string(port_)) {
        res.status = 403;
        res.set_content("stylrun --serve answers only requests to its own address\n", "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    svr.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(live_page::kIndexHtml, "text/html"); });
    svr.Get("/live.js", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(live_page::kLiveJs, "text/javascript");
    });
    svr.Get("/state", [this](const httplib::Request& req, httplib::Response& res) { state(req, res); });
    svr.Get("/frame", [this](const httplib::Request& req, httplib::Response& res) { frame(req, res); });
    svr.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (res.body.empty()) res.set_content(std::to_string(res.status) + "\n", "text/plain");
    });
    port_ = o_.port > 0 ? (svr.bind_to_port("127.0.0.1", o_.port) ? o_.port : -1) : svr.bind_to_any_port("127.0.0.1");
    if (port_ <= 0) throw Error("cannot listen on 127.0.0.1" + (o_.port > 0 ? ":" + std::to_string(o_.port) : std::string()));
    std::thread watcher([this] { watch(); });
    ready("http://127.0.0.1:" + std::to_string(port_) + "/");
    svr.listen_after_bind();
    stop_ = true;
    watcher.join();
  }

 private:
  // Compiles the style and, when it compiles, makes its renderer; a style with errors keeps the
  // last good renderer and publishes its diagnostics. Either way the version moves on.
  void recompile() {
    stylc::CompileOptions co;
    co.style_path = o_.style;
    co.quality.settings = o_.quality;
    co.target = "spirv";
    co.output_path = fs::path(o_.style).stem().string() + ".spv";
    // The stamps are taken before reading, so a write during the compile triggers another one.
    std::vector<Stamp> stamps = {stamp(o_.style)};
    stylc::CompileResult r = stylc::compile(co);
    std::unique_ptr<StylePlan> plan;
    std::unique_ptr<StyleRenderer> renderer;
    std::string diagnostics = r.diagnostics_text;
    if (r.ok) {
      for (const std::string& d : r.dependencies)
        if (d != o_.style) stamps.push_back(stamp(d));
      try {
        plan = std::make_unique<StylePlan>(plan_from(r));
        std::lock_guard<std::mutex> gpu(gpu_);
        renderer = std::make_unique<StyleRenderer>(*ctx_, *plan, VkExtent2D{o_.width, o_.height});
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
    std::lock_guard<std::mutex> gpu(gpu_);
    std::lock_guard<std::mutex> lock(mutex_);
    stamps_ = std::move(stamps);
    ok_ = renderer != nullptr;
    diagnostics_ = diagnostics;
    if (renderer) {
      renderer_.reset();  // before the plan it refers to
      plan_ = std::move(plan);
      renderer_ = std::move(renderer);
      lights_ = world_lights(*plan_, ViewSettings{});
    }
    ++version_;
    changed_.notify_all();
  }

  void watch() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(o_.poll_ms));
      std::vector<Stamp> now;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const Stamp& s : stamps_) now.push_back(stamp(s.path));
        if (now == stamps_) continue;
      }
      recompile();
    }
  }

  nlohmann::json state_json() const {
    nlohmann::json lights = nlohmann::json::array();
    for (const auto& [name, d] : lights_) lights.push_back(light_json(name, d));
    return {{"version", version_},
            {"ok", ok_},
            {"good", renderer_ != nullptr},
            {"diagnostics", diagnostics_},
            {"style", fs::path(o_.style).filename().string()},
            {"width", o_.width},
            {"height", o_.height},
            {"lights", lights},
            {"camera", {{"azimuth", view_.orbit.azimuth_deg}, {"elevation", view_.orbit.elevation_deg}}}};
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
      changed_.wait_for(lock, kLongPoll, [&] { return version_ > after || stop_; });
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(state_json().dump(), "application/json");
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

  void frame(const httplib::Request& req, httplib::Response& res) {
    ViewSettings view;
    const auto az = number(req, "az", 30), el = number(req, "el", 20);
    if (!az || !el) {
      res.status = 400;
      res.set_content("az, el: numbers (degrees)\n", "text/plain");
      return;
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
        return;
      }
      view.light_overrides[key.substr(6)] = glm::normalize(glm::vec3(x, y, z));
    }
    std::lock_guard<std::mutex> gpu(gpu_);
    uint64_t version = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!renderer_) {
        res.status = 409;
        res.set_content("the style has not compiled yet\n", "text/plain");
        return;
      }
      version = version_;
      view_ = view;
    }
    try {
      renderer_->render(*gpu_mesh_, bounds_, view);
      const FloatImage img = renderer_->color();
      std::string bytes(img.pixels.size(), '\0');
      for (size_t i = 0; i < img.pixels.size(); ++i) {
        const float v = img.pixels[i];
        bytes[i] = static_cast<char>(std::lround(std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f) * 255.0f));
      }
      res.set_header("X-Stylc-Version", std::to_string(version));
      res.set_header("Cache-Control", "no-store");
      res.set_content(std::move(bytes), "application/octet-stream");
    } catch (const std::exception& e) {
      res.status = 500;
      res.set_content(std::string("stylrun: error: ") + e.what() + "\n", "text/plain");
    }
  }

  LiveOptions o_;
  std::unique_ptr<Context> ctx_;
  std::unique_ptr<GpuMesh> gpu_mesh_;
  BoundingSphere bounds_;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  // gpu_ serializes the Vulkan work (a render, a new renderer); mutex_ guards the state below.
  // Order: gpu_ before mutex_.
  std::mutex gpu_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  uint64_t version_ = 0;
  bool ok_ = false;
  std::string diagnostics_;
  std::vector<Stamp> stamps_;
  std::unique_ptr<StylePlan> plan_;
  std::unique_ptr<StyleRenderer> renderer_;
  std::map<std::string, glm::vec3> lights_;
  ViewSettings view_;
};

}  // namespace

void serve_live(const LiveOptions& options, const std::function<void(const std::string& url)>& ready) {
  LiveServer server(options);
  server.run(ready);
}

}  // namespace stylrun
