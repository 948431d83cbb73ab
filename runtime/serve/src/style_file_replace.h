#pragma once
// Replaces the style file's text for the page (an edit, a fit) only if the file still holds the
// text the page's change was made on, with no window in which an editor's save is overwritten:
// the file is first renamed aside (an editor's save from then on makes a new file at its name),
// the aside file is checked to be that text, and the new text is put in place with
// renameat2(RENAME_NOREPLACE), which fails if a save made a file there meanwhile. On a mismatch
// the aside file is put back (unless a newer save took its place). The new file keeps the old
// one's mode and, where the system lets this user, its owner and group. A file with several hard
// links is refused: a rename would split them, and a write in place has no such check.
#include <mutex>
#include <string>

namespace stylrun::live {

struct Replaced {
  int status = 200;    // 200 written; 409 the file is not `expected` (or changed meanwhile); 400 refused; 500 failed
  std::string error;   // when not written
  std::string backup;  // the backup's file name (in the style's folder), when one was asked for
};

// `path` is the file to replace (a link already resolved); `expected` the text the change was
// made on. With `backup`, the old text is also kept beside it under a name that exists nowhere
// yet: STYLE.yaml~, or GNU's numbered STYLE.yaml.~N~ when that exists (an editor's backup is
// never replaced). The backup and the new text are both written, or neither.
Replaced replace_if_unchanged(const std::string& path, const std::string& expected, const std::string& text, bool backup);

// Held by the caller around its read of the file and the replacement; termination
// (signal_cleanup.h) takes it first, so that the file is never left aside.
std::mutex& style_write_mutex();

}  // namespace stylrun::live
