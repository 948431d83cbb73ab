#include "test_support.h"

#include <fstream>
#include <random>

namespace stylrun::test {

Context& gpu() {
  static Context ctx([] {
    ContextOptions options;
    options.validation = true;
    return options;
  }());
  return ctx;
}

std::filesystem::path mesh_dir() { return STYLRUN_TEST_MESH_DIR; }

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("stylrun-test-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_file(const std::filesystem::path& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
  if (!out) throw std::runtime_error("test could not write " + path.string());
}

}  // namespace stylrun::test
