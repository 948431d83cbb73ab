// The tinygltf implementation lives here (the only translation unit defining
// TINYGLTF_IMPLEMENTATION). Images are never decoded: the runtime needs geometry only, so no
// image library is linked.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include "gltf/gltf_model.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "stylrun/error.h"

namespace stylrun::gltf {
namespace {

namespace fs = std::filesystem;

// Accepts embedded (data: URI) images without decoding them.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                  void*) {
  return true;
}

// File access for tinygltf (the buffers it loads), confined to the mesh's folder: a relative uri
// such as "../../../etc/passwd" is refused, and so is anything that is not a regular file (a FIFO
// or /dev/zero would block or never end) or is larger than kMaxGltfFileBytes.
struct Confinement {
  fs::path root;  // the mesh's folder, canonical
};

std::string confined_problem(const std::string& file, const Confinement& c, fs::path& resolved) {
  std::error_code ec;
  resolved = fs::weakly_canonical(file, ec);
  if (ec) return "cannot resolve '" + file + "'";
  auto [r, p] = std::mismatch(c.root.begin(), c.root.end(), resolved.begin(), resolved.end());
  if (r != c.root.end()) return "'" + file + "' is outside the mesh's folder " + c.root.string();
  if (!fs::is_regular_file(resolved, ec)) return "'" + file + "' is not a regular file";
  const std::uintmax_t size = fs::file_size(resolved, ec);
  if (ec || size > kMaxGltfFileBytes) return "'" + file + "' is larger than " + std::to_string(kMaxGltfFileBytes >> 20) + " MiB";
  return {};
}

// Any existing path "exists", so that confined_read() is asked and says what is wrong with it
// (tinygltf would only say "File not found").
bool confined_exists(const std::string& file, void*) {
  std::error_code ec;
  return fs::exists(file, ec);
}

std::string unexpanded(const std::string& file, void*) { return file; }  // no ~ or $VAR expansion

bool read_bytes(const fs::path& path, std::vector<unsigned char>& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), {});
  return !in.bad();
}

bool confined_read(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
  fs::path resolved;
  if (std::string problem = confined_problem(file, *static_cast<Confinement*>(user), resolved); !problem.empty()) {
    if (err) *err += problem;
    return false;
  }
  if (!read_bytes(resolved, *out)) {
    if (err) *err += "cannot read '" + file + "'";
    return false;
  }
  return true;
}

bool no_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "stylrun writes no glTF files";
  return false;
}

uint32_t le32(const unsigned char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;  // glTF is little-endian, as is every machine stylrun builds for
}

// The JSON text of a .gltf (the whole file) or .glb (its first chunk, when it is one).
std::pair<const char*, size_t> json_text(const std::vector<unsigned char>& bytes, bool binary) {
  const char* text = reinterpret_cast<const char*>(bytes.data());
  if (!binary) return {text, bytes.size()};
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) return {text, 0};  // tinygltf says why
  const size_t length = std::min<size_t>(le32(bytes.data() + 12), bytes.size() - 20);
  return {text + 20, length};
}

// Required extensions that do not change geometry, or that this loader handles itself
// (KHR_mesh_quantization: integer attributes, converted by AccessorReader::floats).
bool extension_supported(const std::string& name) {
  return name == "KHR_mesh_quantization" || name == "KHR_texture_transform" || name.rfind("KHR_materials_", 0) == 0;
}

void check_required_extensions(const std::vector<std::string>& required, const std::string& what) {
  for (size_t i = 0; i < required.size(); ++i) {
    if (extension_supported(required[i])) continue;
    const bool compressed = required[i] == "EXT_meshopt_compression" || required[i] == "KHR_meshopt_compression" ||
                            required[i] == "KHR_draco_mesh_compression";
    throw Error(what + ": extensionsRequired[" + std::to_string(i) + "]: requires the unsupported glTF extension " +
                required[i] + (compressed ? " (compressed geometry, which stylrun does not decode)" : "") +
                "; stylrun supports KHR_mesh_quantization, KHR_texture_transform and KHR_materials_* as required "
                "extensions: write the file without the others");
  }
}

// The JSON's extensionsRequired when tinygltf refused the file: a compressed file fails in
// tinygltf for what the extension does (a meshopt fallback buffer has no uri), and the
// extension is the reason to give. Empty when the JSON itself does not parse.
std::vector<std::string> required_extensions(const char* text, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(text, text + size, nullptr, false);
  std::vector<std::string> out;
  if (!j.is_object() || !j.contains("extensionsRequired") || !j["extensionsRequired"].is_array()) return out;
  for (const nlohmann::json& e : j["extensionsRequired"])
    if (e.is_string()) out.push_back(e.get<std::string>());
  return out;
}

}  // namespace

int json_depth(const char* text, size_t size, int limit) {
  int depth = 0, deepest = 0;
  for (size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < size && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

tinygltf::Model read_model(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(what + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw Error(what + ": not a regular file");
  if (fs::file_size(path, ec) > kMaxGltfFileBytes)
    throw Error(what + ": larger than " + std::to_string(kMaxGltfFileBytes >> 20) + " MiB");
  std::vector<unsigned char> bytes;
  if (!read_bytes(path, bytes)) throw Error(what + ": cannot read");

  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool binary = ext == ".glb";
  const auto [text, size] = json_text(bytes, binary);
  if (json_depth(text, size, kMaxGltfJsonDepth) > kMaxGltfJsonDepth)
    throw Error(what + ": its JSON nests deeper than " + std::to_string(kMaxGltfJsonDepth) + " levels");

  // The folder the file is named in (buffer uris are relative to it), canonical: a symlinked
  // .gltf reads its buffers beside the link.
  Confinement confinement{fs::weakly_canonical(fs::absolute(path).parent_path(), ec)};
  if (ec || confinement.root.empty()) throw Error(what + ": cannot resolve its folder");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(ignore_image, nullptr);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{confined_exists, unexpanded, confined_read, no_write, &confinement});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  const std::string base = confinement.root.string();
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base)
                : loader.LoadASCIIFromString(&model, &err, &warn, text, static_cast<unsigned>(size), base);
  } catch (const std::bad_alloc&) {
    throw Error(what + ": cannot parse: out of memory");
  } catch (const std::exception& e) {  // nlohmann::json may throw on malformed input
    throw Error(what + ": cannot parse: " + e.what());
  }
  if (!ok) {
    check_required_extensions(required_extensions(text, size), what);
    while (!err.empty() && err.back() == '\n') err.pop_back();
    throw Error(what + ": cannot parse: " + (err.empty() ? std::string("unknown error") : err));
  }
  check_required_extensions(model.extensionsRequired, what);
  return model;
}

}  // namespace stylrun::gltf
