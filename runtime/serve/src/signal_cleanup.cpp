#include "signal_cleanup.h"

#include <pthread.h>
#include <signal.h>

#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

#include "stylc/output.h"
#include "style_file_replace.h"

namespace stylrun::live {
namespace {

std::mutex registry_mutex;
std::set<pid_t> child_groups;
std::set<std::string> folders;

sigset_t termination_signals() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGTERM);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGHUP);
  return s;
}

[[noreturn]] void clean_up_and_die(int sig) {
  // Never released: no replacement starts after this, and the one under way has ended.
  style_write_mutex().lock();
  stylc::commit_mutex().lock();
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    for (pid_t g : child_groups) kill(-g, SIGKILL);
    std::error_code ec;
    for (const std::string& f : folders) std::filesystem::remove_all(f, ec);
  }
  stylc::remove_all_temporaries_now();
  signal(sig, SIG_DFL);
  const sigset_t s = termination_signals();
  pthread_sigmask(SIG_UNBLOCK, &s, nullptr);
  raise(sig);
  _exit(128 + sig);
}

}  // namespace

void handle_termination_signals() {
  const sigset_t s = termination_signals();
  pthread_sigmask(SIG_BLOCK, &s, nullptr);
  std::thread([s] {
    int sig = 0;
    while (sigwait(&s, &sig) != 0) {
    }
    clean_up_and_die(sig);
  }).detach();
}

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
