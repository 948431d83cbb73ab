#pragma once
// Reading a .gltf or .glb file into tinygltf's model, as a hostile file would be read: the file
// and every buffer it names must be regular files of at most kMaxGltfFileBytes inside the
// mesh's folder, and the JSON may nest at most kMaxGltfJsonDepth deep (tinygltf converts
// `extras` recursively, so depth is stack), and every required extension must be one the loader
// supports (named, with what is supported, even where tinygltf fails first, as on a meshopt
// file's fallback buffer). Nothing else is checked here: indices, offsets and counts are checked
// where they are used (gltf_accessors.h, mesh_gltf.cpp).
#include <cstdint>
#include <filesystem>
#include <string>

#include <tiny_gltf.h>

namespace stylrun::gltf {

constexpr std::uintmax_t kMaxGltfFileBytes = std::uintmax_t{1} << 30;
constexpr int kMaxGltfJsonDepth = 128;

// Throws stylrun::Error starting with `what`.
tinygltf::Model read_model(const std::filesystem::path& path, const std::string& what);

// The deepest nesting of arrays and objects in JSON text (strings skipped); stops counting and
// returns as soon as `limit` is exceeded. Exposed for its test.
int json_depth(const char* text, size_t size, int limit);

}  // namespace stylrun::gltf
