#pragma once
// What the live server's tests share: stylrun --serve as a user runs it, a child process on a
// style file in a temporary folder, its URL read from its first line of output, then HTTP to
// 127.0.0.1 only, each request with a timeout.
#include <httplib.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>

namespace live_test {

namespace fs = std::filesystem;

inline const std::string kToon =
    "stylc: 1\n"
    "lights: { key: { azimuth: 40, elevation: 35 } }\n"
    "maps:\n"
    "  bands: { stops: [[0, '#203050'], [0.55, '#6080c0'], [0.8, '#f0e0c0']], interpolation: constant }\n"
    "layers:\n"
    "  - behavior: diffuse(key)\n"
    "    color_map: bands\n";

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("stylc-live-" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Replaces the file in one rename, as editors that save atomically do.
inline void save(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, file);
}

// The server as a child process; killed at the end of the test.
class Server {
 public:
  // `env`: NAME=VALUE settings for the server's environment.
  Server(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      std::vector<char*> argv;
      static std::string bin = STYLRUN_BIN;
      argv.push_back(bin.data());
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(bin.c_str(), argv.data());
      _exit(127);
    }
    close(out[1]);
    out_ = out[0];
    // The first line is the URL; 60 s at most for the Vulkan context and the first compile.
    std::string line;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < until) {
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 1000) <= 0) continue;
      char c;
      if (read(out_, &c, 1) != 1) break;
      line += c;
    }
    url_ = line.substr(0, line.find('\n'));
  }
  ~Server() {
    terminate();
    if (out_ >= 0) close(out_);
  }
  // SIGTERM, and its wait status once it has ended.
  int terminate() {
    int status = 0;
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, &status, 0);
      pid_ = -1;
    }
    return status;
  }
  const std::string& url() const { return url_; }
  pid_t pid() const { return pid_; }
  int port() const {
    const auto colon = url_.rfind(':');
    return colon == std::string::npos ? -1 : std::atoi(url_.c_str() + colon + 1);
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port());
    c.set_connection_timeout(5);
    c.set_read_timeout(20);
    return c;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string url_;
};

inline nlohmann::json state(const Server& s, std::optional<uint64_t> after = std::nullopt) {
  auto c = s.client();
  auto r = c.Get(after ? "/state?after=" + std::to_string(*after) : std::string("/state"));
  if (!r || r->status != 200) return nullptr;
  return nlohmann::json::parse(r->body);
}

// Waits (a bounded number of long polls) until the version passes `v`.
inline nlohmann::json next_state(const Server& s, uint64_t v) {
  for (int i = 0; i < 3; ++i) {
    nlohmann::json j = state(s, v);
    if (!j.is_null() && j["version"].get<uint64_t>() > v) return j;
  }
  return nullptr;
}

inline std::string frame(const Server& s, const std::string& q = "az=30&el=20") {
  auto c = s.client();
  auto r = c.Get("/frame?" + q);
  return r && r->status == 200 ? r->body : std::string();
}

inline int status_of(const Server& s, const std::string& path, const httplib::Headers& headers = {}) {
  auto c = s.client();
  auto r = c.Get(path, headers);
  return r ? r->status : -1;
}

inline std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}


// A style's text in a file of a folder of its own, served with `args` (after --serve STYLE).
struct ServedStyle {
  TempDir dir;
  fs::path style;
  Server server;
  ServedStyle(const std::string& text, const std::vector<std::string>& args, const std::string& name = "toon.yaml")
      : style(saved(dir.path / name, text)), server(with_style(style, args)) {}

 private:
  static fs::path saved(const fs::path& file, const std::string& text) {
    save(file, text);
    return file;
  }
  static std::vector<std::string> with_style(const fs::path& style, std::vector<std::string> args) {
    args.insert(args.begin(), {"--serve", style.string()});
    return args;
  }
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A POST's status and body (-1 when no answer came).
inline std::pair<int, std::string> post(const Server& s, const std::string& path, const std::string& body,
                                        const char* type = "application/json") {
  auto c = s.client();
  auto r = c.Post(path, body, type);
  return r ? std::pair{r->status, r->body} : std::pair{-1, std::string()};
}

// The base /source names the file's current text by.
inline std::string source_base(const Server& s) {
  auto c = s.client();
  auto r = c.Get("/source");
  if (!r || r->status != 200) return "";
  return nlohmann::json::parse(r->body)["base"].get<std::string>();
}

}  // namespace live_test
