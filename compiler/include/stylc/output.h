#pragma once
// All-or-nothing output: every file is first written beside its destination under a temporary
// name, and only when all of them are complete are they renamed into place. On any failure the
// temporaries are removed, so no output file is created and no existing one changes.
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace stylc {

struct Atlas;

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();  // removes temporaries that were not committed

  void add_text(const std::string& path, const std::string& text);  // any bytes, as they are
  void add_binary(const std::string& path, const std::vector<uint32_t>& words);
  void add_atlas(const std::string& path, const Atlas& atlas);
  // A file this run read (the style, its images): no output may be it.
  void protect(const std::string& path);

  // Checks the set (no two outputs one file, no output an input, no output an existing folder,
  // device or FIFO, every folder there), then writes every temporary, then renames them all.
  // Returns false and sets `error` on failure; nothing is written or changed then.
  bool commit(std::string& error);
  bool check(std::string& error) const;
  // The output that is the file `path`, as check() compares them, or "": stylc --out-dir refuses
  // a style's outputs that are another style's inputs with it.
  std::string output_at(const std::string& path) const;

 private:
  struct Entry {
    std::string path;
    std::string bytes;
    const Atlas* atlas = nullptr;
    std::string temp;
  };
  std::vector<Entry> entries_;
  std::vector<std::string> inputs_;
  void remove_temporaries();
};

// For signal handlers: removes every temporary of every live OutputSet (async-signal-safe).
void remove_all_temporaries_now();
// Held by every OutputSet while it renames its temporaries into place. A program committing sets
// from several threads handles termination signals in one thread that takes this lock first, so
// a set halfway through its renames is never cut (stylc --out-dir does).
std::mutex& commit_mutex();
// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread (and so in every thread it starts later:
// call it before any other thread starts) and waits for them in a thread of its own, which runs
// `before` (a program's own clean-up: children, folders), takes commit_mutex() so that no set is
// cut halfway through its renames, removes every temporary and ends the process by the signal.
// For programs with several threads (stylc --out-dir, stylfit's Vulkan driver, stylrun --serve),
// where a handler could otherwise run in any of them.
void handle_termination_signals(std::function<void()> before = {});

}  // namespace stylc
