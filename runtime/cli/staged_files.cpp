#include "staged_files.h"

#include <unistd.h>

#include "stylrun/error.h"

namespace stylrun::cli {

namespace fs = std::filesystem;

StagedFiles::~StagedFiles() {
  if (committed_) return;
  for (const auto& [temp, destination] : files_) {
    std::error_code ec;
    fs::remove(temp, ec);
  }
}

fs::path StagedFiles::stage(const fs::path& destination) {
  for (const auto& [temp, other] : files_)
    if (other == destination) throw Error("two outputs would be " + destination.string());
  std::error_code ec;
  if (fs::exists(destination, ec) && !fs::is_regular_file(destination, ec))
    throw Error("cannot write " + destination.string() + ": it exists and is not a regular file");
  // A short name (the ".tmp." infix matches .gitignore): a long destination name must not make
  // the temporary's exceed the file system's 255 bytes.
  fs::path temp = destination.parent_path() /
                  (".stylrun.tmp." + std::to_string(::getpid()) + "." + std::to_string(files_.size()) +
                   destination.extension().string());
  files_.emplace_back(temp, destination);
  return temp;
}

void StagedFiles::commit() {
  for (const auto& [temp, destination] : files_) {
    std::error_code ec;
    fs::rename(temp, destination, ec);
    if (ec) throw Error("cannot write " + destination.string() + ": " + ec.message());
  }
  committed_ = true;
}

}  // namespace stylrun::cli
