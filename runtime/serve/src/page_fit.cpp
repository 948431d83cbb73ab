#include "page_fit.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>

#include "child_process.h"
#include "signal_cleanup.h"
#include "stylrun/image_io.h"
#include "stylrun/view_json.h"

namespace stylrun::live {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr auto kFitLimit = std::chrono::seconds(120);

// A folder of its own for one fit, removed with everything in it (on termination too).
struct WorkDir {
  fs::path path;
  WorkDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("stylrun-fit-" + std::to_string(rd()) + std::to_string(rd()));
    register_temporary_folder(path.string());
    if (!fs::create_directory(path)) {  // never someone else's folder
      unregister_temporary_folder(path.string());
      throw std::runtime_error(path.string() + " exists");
    }
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
    unregister_temporary_folder(path.string());
  }
};

// stylfit beside this program; STYLRUN_STYLFIT names another (the tests' stand-in).
std::string stylfit_program() {
  const char* other = std::getenv("STYLRUN_STYLFIT");
  return other && *other ? other : beside_this_program("stylfit");
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// stylfit's messages ("FILE: error: ...") and its report name the temporary files: the page
// names them the page's strokes, view and fitted style, and no path of the folder is left.
std::string page_words(std::string text, const WorkDir& dir, const std::string& style_name) {
  const std::string folder = dir.path.string();
  for (const auto& [from, to] : {std::pair{folder + "/painting.png", std::string("the page's strokes")},
                                 std::pair{folder + "/view.json", std::string("the page's view")},
                                 std::pair{folder + "/fitted.yaml", style_name}, std::pair{folder + "/", std::string()},
                                 std::pair{folder, std::string("the fit's folder")}})
    for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// The running fit's last --progress line, for GET /fit-progress while POST /fit waits.
std::mutex progress_mutex;
bool fit_running = false;
std::string fit_stage;

void set_progress(bool running, const std::string& stage) {
  std::lock_guard<std::mutex> lock(progress_mutex);
  fit_running = running;
  fit_stage = stage;
}

// stylfit --progress on a pipe: "stylfit: STAGE (N), at S s", a line per stage. Read by hand:
// std::regex recurses per character, and a line may be 4 KiB.
bool is_progress_line(const std::string& line) {
  const std::string prefix = "stylfit: ";
  if (line.compare(0, prefix.size(), prefix) != 0 || line.size() < prefix.size() + 2 ||
      line.compare(line.size() - 2, 2, " s") != 0)
    return false;
  const size_t at = line.rfind("), at ");
  const size_t open = at == std::string::npos ? at : line.rfind(" (", at);
  if (open == std::string::npos || open < prefix.size()) return false;
  auto digits = [&](size_t from, size_t to, bool point) {
    bool any = false;
    for (size_t i = from; i < to; ++i) {
      if (point && line[i] == '.') {
        point = false;
        continue;
      }
      if (line[i] < '0' || line[i] > '9') return false;
      any = true;
    }
    return any;
  };
  return digits(open + 2, at, false) && digits(at + 6, line.size() - 2, true);
}

// Running stays set while this lives, whatever way the fit ends.
struct ProgressScope {
  ProgressScope() { set_progress(true, "starting stylfit"); }
  ~ProgressScope() { set_progress(false, ""); }
};

}  // namespace

nlohmann::json fit_progress() {
  std::lock_guard<std::mutex> lock(progress_mutex);
  return json{{"running", fit_running}, {"stage", fit_stage}};
}

EditAnswer fit_painting(const std::string& style_path, const std::string& base, const std::string& mesh,
                        const FrameUniforms& frame, const FloatImage& painting) {
  // One fit at a time: each is seconds of both cores.
  static std::mutex one_fit;
  std::lock_guard<std::mutex> lock(one_fit);
  // A fit queued behind another runs only on the text it was painted over: the one before it
  // may have replaced it.
  if (EditAnswer stale = check_base(style_path, base); stale.status != 200) return stale;
  const std::string style_name = fs::path(style_path).filename().string();
  try {
    WorkDir dir;
    {
      std::ofstream view(dir.path / "view.json");
      view << view_json_text(frame);
      if (!view.flush()) return {500, json{{"error", "cannot write the view for stylfit"}}};
    }
    write_png(dir.path / "painting.png", painting);
    const std::string fitted = (dir.path / "fitted.yaml").string(), report = (dir.path / "report.md").string();
    const ProgressScope progress;
    const ChildResult r = run_child({stylfit_program(), "--mesh", mesh, "--sample",
                                     (dir.path / "view.json").string() + "=" + (dir.path / "painting.png").string(), "-o",
                                     fitted, "--report", report, "--progress"},
                                    kFitLimit, [](const std::string& line) {
                                      if (!is_progress_line(line)) return true;
                                      set_progress(true, line.substr(std::string("stylfit: ").size()));
                                      return false;
                                    });
    if (!r.started) return {500, json{{"error", "cannot run stylfit (it is built beside stylrun)"}}};
    if (r.timed_out) return {500, json{{"error", "stylfit took more than 120 s: stopped"}}};
    if (r.exit_code != 0)
      return {r.exit_code == 1 ? 400 : 500, json{{"error", page_words(r.err.empty() ? "stylfit failed" : r.err, dir, style_name)}}};
    EditAnswer written = replace_style_file(style_path, base, read_text(fitted));
    if (written.status != 200) return written;
    json summary = json::array();
    std::istringstream lines(page_words(r.out, dir, style_name));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) summary.push_back(line);
    written.body["summary"] = summary;
    written.body["report"] = page_words(read_text(report), dir, style_name);
    return written;
  } catch (const std::exception& e) {
    return {500, json{{"error", std::string("cannot fit the strokes: ") + e.what()}}};
  }
}

}  // namespace stylrun::live
