#include "style_file_replace.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace stylrun::live {
namespace {

namespace fs = std::filesystem;

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) close(fd);
  }
};

// A temporary file beside the style, removed unless released (put in place).
struct Temp {
  std::string path;
  Temp() = default;
  Temp(const Temp&) = delete;
  ~Temp() {
    if (!path.empty()) unlink(path.c_str());
  }
};

// At most `limit` bytes: a file longer than the text it is compared with is not that text.
bool read_at_most(int fd, size_t limit, std::string& out) {
  out.clear();
  char buf[1 << 16];
  while (out.size() <= limit) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) return true;
    out.append(buf, static_cast<size_t>(n));
  }
  return true;
}

bool holds(const std::string& path, const std::string& text) {
  Fd f{open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  std::string now;
  return f.fd >= 0 && read_at_most(f.fd, text.size() + 1, now) && now == text;
}

// ".NAME.WHAT-XXXXXX" beside `target`, holding `text`, with the old file's mode and owner (the
// owner only where this user may give it: chown before chmod, which a chown may clear bits of).
bool write_beside(const fs::path& target, const char* what, const std::string& text, const struct stat& old, Temp& t,
                  std::string& error) {
  std::string name = (target.parent_path() / ("." + target.filename().string() + "." + what + "-XXXXXX")).string();
  Fd f{mkostemp(name.data(), O_CLOEXEC)};
  if (f.fd < 0) {
    error = "cannot write beside it: " + std::string(std::strerror(errno));
    return false;
  }
  t.path = name;
  // Another user's file keeps this user as its owner (and its group, where this user is in it).
  if (fchown(f.fd, old.st_uid, old.st_gid) != 0 && fchown(f.fd, static_cast<uid_t>(-1), old.st_gid) != 0) errno = 0;
  fchmod(f.fd, old.st_mode & 07777);
  for (size_t at = 0; at < text.size();) {
    const ssize_t n = write(f.fd, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "cannot write beside it: " + std::string(std::strerror(errno));
      return false;
    }
    at += static_cast<size_t>(n);
  }
  if (fsync(f.fd) != 0) {
    error = "cannot write beside it: " + std::string(std::strerror(errno));
    return false;
  }
  return true;
}

// `from` renamed to `to` unless `to` exists (EEXIST then); 0 or an errno.
int place_noreplace(const std::string& from, const std::string& to) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return errno;
  // A filesystem without RENAME_NOREPLACE: link() refuses an existing name too.
  if (link(from.c_str(), to.c_str()) != 0) return errno;
  unlink(from.c_str());
  return 0;
}

// The backup's name, as GNU's `--backup=existing`: STYLE.yaml~ while it is free, else
// STYLE.yaml.~N~ past the highest N in the folder. Never an existing file.
int place_backup(Temp& t, const fs::path& target, std::string& placed) {
  const std::string simple = target.string() + "~";
  int e = place_noreplace(t.path, simple);
  if (e != EEXIST) {
    if (e == 0) placed = simple, t.path.clear();
    return e;
  }
  const std::string prefix = target.filename().string() + ".~";
  unsigned long next = 1;
  std::error_code ec;
  for (const fs::directory_entry& d : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string f = d.path().filename().string();
    if (f.size() <= prefix.size() + 1 || f.rfind(prefix, 0) != 0 || f.back() != '~') continue;
    const std::string digits = f.substr(prefix.size(), f.size() - prefix.size() - 1);
    if (digits.size() < 10 && digits.find_first_not_of("0123456789") == std::string::npos)
      next = std::max(next, std::stoul(digits) + 1);
  }
  for (int tries = 0; tries < 100; ++tries, ++next) {
    const std::string numbered = target.string() + ".~" + std::to_string(next) + "~";
    e = place_noreplace(t.path, numbered);
    if (e == 0) placed = numbered, t.path.clear();
    if (e != EEXIST) return e;
  }
  return EEXIST;
}

Replaced refused(int status, std::string error) { return {status, std::move(error), {}}; }

}  // namespace

std::mutex& style_write_mutex() {
  static std::mutex m;
  return m;
}

Replaced replace_if_unchanged(const std::string& path, const std::string& expected, const std::string& text, bool backup) {
  const fs::path target(path);
  const std::string name = target.filename().string();
  const std::string conflict = name + " changed since the page read it (saved in an editor?): the edit was not written";
  struct stat old {};
  {
    Fd f{open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (f.fd < 0 || fstat(f.fd, &old) != 0) return refused(409, name + ": cannot be read: " + std::strerror(errno));
    if (!S_ISREG(old.st_mode)) return refused(400, name + ": not a regular file: the page writes only a style file");
    if (old.st_nlink > 1)
      return refused(400, name + " has " + std::to_string(old.st_nlink) +
                              " hard links: the page does not write it (a new file would split the links, and a write "
                              "in place could be seen half done); edit it in the text editor, or remove the other links");
    std::string now;
    if (!read_at_most(f.fd, expected.size() + 1, now) || now != expected) return refused(409, conflict);
  }
  std::string error;
  Temp fresh, copy, aside;
  if (!write_beside(target, "new", text, old, fresh, error) || (backup && !write_beside(target, "old", expected, old, copy, error)))
    return refused(500, name + ": " + error);
  Replaced done;
  if (backup) {
    if (const int e = place_backup(copy, target, done.backup); e != 0)
      return refused(500, name + ": cannot keep its old text beside it: " + std::strerror(e));
  }
  struct BackupUndo {
    std::string path;
    ~BackupUndo() {
      if (!path.empty()) unlink(path.c_str());
    }
  } undo{done.backup};
  // Aside: from here on, an editor's save makes a new file at `path`.
  {
    std::string reserved = (target.parent_path() / ("." + name + ".aside-XXXXXX")).string();
    Fd r{mkostemp(reserved.data(), O_CLOEXEC)};
    if (r.fd < 0) return refused(500, name + ": cannot write beside it: " + std::strerror(errno));
    aside.path = reserved;
  }
  if (rename(path.c_str(), aside.path.c_str()) != 0) {
    const int e = errno;
    return refused(e == ENOENT ? 409 : 500, e == ENOENT ? conflict : name + ": " + std::strerror(e));
  }
  if (!holds(aside.path, expected)) {
    // A save after the check above: it goes back, unless an even newer one is there already.
    if (place_noreplace(aside.path, path) == 0) aside.path.clear();
    return refused(409, conflict);
  }
  if (const int e = place_noreplace(fresh.path, path); e != 0) {
    if (e == EEXIST) return refused(409, conflict);  // a save since the rename aside: it stays
    if (place_noreplace(aside.path, path) == 0) aside.path.clear();
    return refused(500, name + ": " + std::strerror(e));
  }
  fresh.path.clear();
  undo.path.clear();
  if (!done.backup.empty()) done.backup = fs::path(done.backup).filename().string();
  return done;
}

}  // namespace stylrun::live
