#pragma once
// All-or-nothing for stylrun's outputs (the image, every turntable frame and the sheet, the
// debug views): each file is written under a temporary name beside its destination as soon as
// it is ready, so no frame has to stay in memory, and all are renamed into place only when the
// run has succeeded. A run that fails midway removes its temporaries and leaves no output.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace stylrun::cli {

class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();  // removes what was not committed

  // Where to write the file that is to end up at `destination`. Throws stylrun::Error when two
  // staged files have one destination.
  std::filesystem::path stage(const std::filesystem::path& destination);
  // Renames every staged file into place; throws stylrun::Error naming the file that failed.
  void commit();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // temporary, destination
  bool committed_ = false;
};

}  // namespace stylrun::cli
