#include "signal_cleanup.h"

#include <signal.h>

#include <filesystem>
#include <mutex>
#include <set>

#include "stylc/output.h"
#include "style_file_replace.h"

namespace stylrun::live {
namespace {

std::mutex registry_mutex;
std::set<pid_t> child_groups;
std::set<std::string> folders;

// Runs in stylc's signal thread, before it removes the OutputSets' temporaries and ends the process.
void clean_up() {
  // Never released: no replacement starts after this, and the one under way has ended.
  style_write_mutex().lock();
  std::lock_guard<std::mutex> lock(registry_mutex);
  for (pid_t g : child_groups) kill(-g, SIGKILL);
  std::error_code ec;
  for (const std::string& f : folders) std::filesystem::remove_all(f, ec);
}

}  // namespace

void handle_termination_signals() { stylc::handle_termination_signals(clean_up); }

pid_t start_registered_child(const std::function<pid_t()>& spawn) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  const pid_t pid = spawn();
  if (pid > 0) child_groups.insert(pid);
  return pid;
}

void unregister_child_group(pid_t group) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  child_groups.erase(group);
}

void register_temporary_folder(const std::string& path) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  folders.insert(path);
}

void unregister_temporary_folder(const std::string& path) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  folders.erase(path);
}

}  // namespace stylrun::live
