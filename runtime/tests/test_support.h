#pragma once
// Shared helpers for the runtime tests.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "stylrun/context.h"

namespace stylrun::test {

// One lavapipe context per test process, with validation (and synchronization validation) on.
Context& gpu();

// Fixture for tests that touch Vulkan: fails the test if it caused any validation message.
class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { messages_before_ = gpu().validation_message_count(); }
  void TearDown() override {
    EXPECT_EQ(gpu().validation_message_count(), messages_before_)
        << "the validation layer reported problems (printed above)";
  }

 private:
  uint64_t messages_before_ = 0;
};

// The shared sample meshes (never copied into the repository).
std::filesystem::path mesh_dir();

// A fresh directory under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void write_file(const std::filesystem::path& path, const std::string& contents);

}  // namespace stylrun::test
