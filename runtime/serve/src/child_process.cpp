// posix_spawn and poll, by hand: Debian 12 packages no small process library for C++ (the tests
// and benchmarks fork and exec the same way).
#include "child_process.h"
#include "signal_cleanup.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <filesystem>

extern char** environ;

namespace stylrun::live {

ChildResult run_child(const std::vector<std::string>& argv, std::chrono::seconds limit,
                      const std::function<bool(const std::string&)>& on_error_line) {
  constexpr size_t kMaxCapture = 64 << 10;
  ChildResult r;
  int out[2], err[2];
  if (pipe2(out, O_CLOEXEC) != 0) return r;
  if (pipe2(err, O_CLOEXEC) != 0) {
    close(out[0]);
    close(out[1]);
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addclose(&actions, err[0]);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // A process group of its own (killed whole on termination, signal_cleanup.h), with the signals
  // this server blocks in its threads unblocked and at their defaults.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, stops;
  sigemptyset(&none);
  sigemptyset(&stops);
  for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGPIPE}) sigaddset(&stops, sig);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &stops);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  int spawned = -1;
  const pid_t pid = start_registered_child([&] {
    pid_t p = -1;
    spawned = posix_spawn(&p, args[0], &actions, &attr, args.data(), environ);
    return spawned == 0 ? p : -1;
  });
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  close(err[1]);
  if (spawned == 0) {
    r.started = true;
    const auto deadline = std::chrono::steady_clock::now() + limit;
    std::array<pollfd, 2> fds{pollfd{out[0], POLLIN, 0}, pollfd{err[0], POLLIN, 0}};
    std::array<std::string*, 2> into{&r.out, &r.err};
    int open_pipes = 2;
    constexpr size_t kMaxLine = 4096;  // a longer line is cut there for on_error_line
    std::string line;
    while (open_pipes > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        r.timed_out = true;
        kill(-pid, SIGKILL);
        break;
      }
      if (poll(fds.data(), fds.size(), static_cast<int>(left.count())) < 0) break;
      for (size_t i = 0; i < fds.size(); ++i) {
        if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        char buf[4096];
        const ssize_t n = read(fds[i].fd, buf, sizeof buf);
        if (n <= 0) {
          fds[i].fd = -1;  // poll ignores it from now on; closed below
          --open_pipes;
        } else if (i == 1 && on_error_line) {
          for (ssize_t k = 0; k < n; ++k) {
            if (buf[k] != '\n') {
              if (line.size() < kMaxLine) line += buf[k];
              continue;
            }
            if (on_error_line(line) && r.err.size() < kMaxCapture) r.err += line.substr(0, kMaxCapture - r.err.size()) + "\n";
            line.clear();
          }
        } else if (into[i]->size() < kMaxCapture) {
          into[i]->append(buf, std::min(static_cast<size_t>(n), kMaxCapture - into[i]->size()));
        }
      }
    }
    if (!line.empty() && on_error_line && on_error_line(line) && r.err.size() < kMaxCapture)
      r.err += line.substr(0, kMaxCapture - r.err.size());
    // Its end waited for, but it is not reaped until its group is killed (what it started and left
    // running goes with it) and unregistered: until then no other group can take its number.
    siginfo_t info{};
    while (waitid(P_PID, pid, &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
    }
    kill(-pid, SIGKILL);
    unregister_child_group(pid);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  }
  close(out[0]);
  close(err[0]);
  return r;
}

std::string beside_this_program(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? name : (self.parent_path() / name).string();
}

}  // namespace stylrun::live
