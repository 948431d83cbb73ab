#pragma once
// For the loader fuzz targets: each unit is written to a file (the loaders read files, as
// stylrun does), in one folder per process, and any exception but the loader's own error type
// is a broken contract.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace stylc::fuzz {

// A folder of this process's own (FUZZ_DIR, else /tmp), made once.
inline std::filesystem::path unit_folder() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("FUZZ_DIR");
    std::filesystem::path d = std::filesystem::path(base ? base : "/tmp") / ("stylc-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_unit(const uint8_t* data, size_t size, const std::string& name) {
  const std::filesystem::path path = unit_folder() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

[[noreturn]] inline void broken(const char* what, const char* detail) {
  std::fprintf(stderr, "fuzz contract broken: %s: %s\n", what, detail);
  std::abort();
}

}  // namespace stylc::fuzz
