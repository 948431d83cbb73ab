#include "stylc/output.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "bake/atlas.h"

namespace stylc {
namespace fs = std::filesystem;

namespace {

// Temporaries of live OutputSets, for remove_all_temporaries_now(). Fixed-size C strings so a
// signal handler can walk them without allocating.
constexpr int kMaxTemps = 256;  // --out-dir: every thread's set at once
char g_temps[kMaxTemps][4096];
std::atomic<bool> g_used[kMaxTemps];
std::mutex g_mutex;

int register_temp(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (path.size() >= sizeof g_temps[0]) return -1;
  for (int i = 0; i < kMaxTemps; ++i) {
    if (!g_used[i]) {
      std::snprintf(g_temps[i], sizeof g_temps[i], "%s", path.c_str());
      g_used[i] = true;
      return i;
    }
  }
  return -1;
}

void unregister_temp(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = 0; i < kMaxTemps; ++i)
    if (g_used[i] && path == g_temps[i]) g_used[i] = false;
}

// Beside the destination (so rename is atomic on one file system), hidden, unique per process
// and per set, keeping the extension (OpenImageIO picks the image format from it).
std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  fs::path p(path);
  // The stem is cut so that the temporary name stays within the 255 bytes a name may have.
  std::string name = "." + p.stem().string().substr(0, 150) + ".tmp-" + std::to_string(getpid()) + "-" +
                     std::to_string(counter++) + p.extension().string().substr(0, 40);
  return (p.parent_path() / name).string();
}

}  // namespace

void remove_all_temporaries_now() {
  for (int i = 0; i < kMaxTemps; ++i)
    if (g_used[i]) unlink(g_temps[i]);
}

std::mutex& commit_mutex() {
  static std::mutex m;
  return m;
}

void handle_termination_signals(std::function<void()> before) {
  sigset_t signals;
  sigemptyset(&signals);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals, sig);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread([signals, before = std::move(before)] {
    int sig = 0;
    while (sigwait(&signals, &sig) != 0) {
    }
    if (before) before();
    commit_mutex().lock();  // never released: the process ends holding it
    remove_all_temporaries_now();
    signal(sig, SIG_DFL);
    pthread_sigmask(SIG_UNBLOCK, &signals, nullptr);
    raise(sig);
    _exit(128 + sig);
  }).detach();
}

OutputSet::~OutputSet() { remove_temporaries(); }

void OutputSet::add_text(const std::string& path, const std::string& text) { entries_.push_back({path, text, nullptr, ""}); }

void OutputSet::add_binary(const std::string& path, const std::vector<uint32_t>& words) {
  entries_.push_back({path, std::string(reinterpret_cast<const char*>(words.data()), words.size() * 4), nullptr, ""});
}

void OutputSet::add_atlas(const std::string& path, const Atlas& atlas) { entries_.push_back({path, "", &atlas, ""}); }

void OutputSet::remove_temporaries() {
  for (auto& e : entries_) {
    if (e.temp.empty()) continue;
    std::error_code ec;
    fs::remove(e.temp, ec);
    unregister_temp(e.temp);
    e.temp.clear();
  }
}

void OutputSet::protect(const std::string& path) { inputs_.push_back(path); }

namespace {

// The same file: the same path once normalized, or (when both exist) the same inode.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec) return true;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

std::string OutputSet::output_at(const std::string& path) const {
  for (const Entry& e : entries_)
    if (same_file(e.path, path)) return e.path;
  return "";
}

// Everything that would make the set fail halfway or destroy something, checked before the
// first byte is written: two outputs that are one file, an output that is an input, an output
// that exists and is not a regular file (a folder, a device such as /dev/null, a FIFO), or whose
// folder does not exist.
bool OutputSet::check(std::string& error) const {
  for (size_t i = 0; i < entries_.size(); ++i) {
    const std::string& path = entries_[i].path;
    for (size_t j = 0; j < i; ++j)
      if (same_file(path, entries_[j].path)) {
        error = "two outputs are the same file '" + path + "'";
        return false;
      }
    for (const std::string& in : inputs_)
      if (same_file(path, in)) {
        error = "output '" + path + "' is an input of this compile ('" + in + "'); refusing to overwrite it";
        return false;
      }
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (fs::exists(st) && !fs::is_regular_file(fs::status(path, ec))) {
      error = "cannot write '" + path + "': it exists and is not a regular file";
      return false;
    }
    const fs::path dir = fs::path(path).parent_path();
    if (!dir.empty() && !fs::is_directory(dir, ec)) {
      error = "cannot write '" + path + "': no such folder '" + dir.string() + "'";
      return false;
    }
  }
  return true;
}

namespace {

// A run killed with SIGKILL cannot remove its temporaries. The next run writing the same files
// removes the ones whose process is gone: `.STEM.tmp-PID-N.EXT` beside an output of this set,
// PID not running.
void remove_stale_temporaries(const std::string& output) {
  const fs::path p(output);
  const std::string prefix = "." + p.stem().string().substr(0, 150) + ".tmp-";
  const std::string suffix = p.extension().string().substr(0, 40);
  // A process in another PID namespace (a container sharing the folder) may look dead from
  // here: only a temporary untouched for an hour is taken as abandoned.
  const auto cutoff = fs::file_time_type::clock::now() - std::chrono::hours(1);
  std::error_code ec;
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // Exactly PID-N followed by the output's extension, as temp_name() writes it.
    if (name.size() < prefix.size() + suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string rest = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    const size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size() ||
        rest.find_first_not_of("0123456789", dash + 1) != std::string::npos)
      continue;
    long pid = 0;
    for (size_t i = 0; i < dash; ++i) {
      if (rest[i] < '0' || rest[i] > '9' || pid > 1 << 22) {
        pid = 0;
        break;
      }
      pid = pid * 10 + (rest[i] - '0');
    }
    if (pid <= 0 || pid == getpid()) continue;
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // running, or not ours to judge
    std::error_code tec;
    if (fs::last_write_time(it->path(), tec) > cutoff || tec) continue;
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace

bool OutputSet::commit(std::string& error) {
  if (!check(error)) return false;
  for (const auto& e : entries_) remove_stale_temporaries(e.path);
  for (auto& e : entries_) {
    e.temp = temp_name(e.path);
    register_temp(e.temp);
    if (e.atlas) {
      std::string why;
      if (!write_atlas(*e.atlas, e.temp, why)) {
        error = "cannot write '" + e.path + "': " + why;
        remove_temporaries();
        return false;
      }
      continue;
    }
    std::ofstream out(e.temp, std::ios::binary | std::ios::trunc);
    out.write(e.bytes.data(), static_cast<std::streamsize>(e.bytes.size()));
    out.close();
    if (!out) {
      error = "cannot write '" + e.path + "': " + std::strerror(errno);
      remove_temporaries();
      return false;
    }
  }
  // Termination signals wait until every rename is done, so an interrupted run leaves the whole
  // set or none of it (the temporaries are removed by the handler before the renames start).
  sigset_t block, previous;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, sig);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  struct Restore {
    sigset_t& mask;
    ~Restore() { pthread_sigmask(SIG_SETMASK, &mask, nullptr); }
  } restore{previous};
  std::lock_guard<std::mutex> renaming(commit_mutex());
  for (auto& e : entries_) {
    std::error_code ec;
    fs::rename(e.temp, e.path, ec);
    if (ec) {
      error = "cannot write '" + e.path + "': " + ec.message();
      remove_temporaries();
      return false;
    }
    unregister_temp(e.temp);
    e.temp.clear();
  }
  return true;
}

}  // namespace stylc
