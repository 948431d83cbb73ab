#include "stylc/output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace stylc {
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t files_in(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST(OutputSet, AllOrNothing) {
  fs::path dir = fs::temp_directory_path() / "stylc_output_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "a.txt") << "old";
  }
  {
    OutputSet out;
    out.add_text((dir / "a.txt").string(), "new a");
    out.add_text((dir / "missing-dir" / "b.txt").string(), "b");  // cannot be written
    std::string error;
    EXPECT_FALSE(out.commit(error));
    EXPECT_NE(error.find("b.txt"), std::string::npos);
  }
  EXPECT_EQ(read(dir / "a.txt"), "old");  // untouched
  EXPECT_EQ(files_in(dir), 1u);           // and no temporaries left behind
  {
    OutputSet out;
    out.add_text((dir / "a.txt").string(), "new a");
    out.add_binary((dir / "c.spv").string(), {0x07230203u, 1u});
    std::string error;
    EXPECT_TRUE(out.commit(error)) << error;
  }
  EXPECT_EQ(read(dir / "a.txt"), "new a");
  EXPECT_EQ(read(dir / "c.spv").size(), 8u);
  EXPECT_EQ(files_in(dir), 2u);
  fs::remove_all(dir);
}

}  // namespace stylc
