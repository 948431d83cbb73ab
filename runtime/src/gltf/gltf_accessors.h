#pragma once
// Accessor data as floats or indices, read as a hostile file would be read: every index is
// checked against its array, every byte range against its buffer with overflow-checked
// arithmetic (a byteOffset near 2^64 must not wrap), and every count against the loader's
// budget before anything that size is allocated. Sparse accessors are applied over their base
// (a buffer view, or zeros).
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace stylrun::gltf {

// The most accessor elements one file may make the loader read, all accessors together (a small
// file can name one huge accessor from many primitives or morph targets): a few seconds' work.
constexpr size_t kMaxElementsRead = size_t{1} << 27;

class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, std::string what) : model_(model), what_(std::move(what)) {}

  // Accessor `index` as `components` floats per element, normalising integer types as the
  // spec prescribes for normalized accessors.
  std::vector<float> floats(int index, int components, const std::string& semantic) const;
  std::vector<uint32_t> indices(int index) const;
  // Its element count, checked to be within `limit`, without reading anything.
  size_t count(int index, const std::string& semantic, size_t limit) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const tinygltf::Accessor& accessor(int index, const std::string& semantic) const;
  // Calls fn(element, bytes of that element) for every element of the accessor: its base
  // (buffer view, else nothing: zeros), then the sparse substitutions in order. With fn a
  // nullptr, only checks every range (sparse indices are checked while reading).
  template <typename Fn>
  void visit(const tinygltf::Accessor& acc, const std::string& semantic, Fn&& fn) const;
  // The bytes of `count` elements of `element_size` bytes, `stride` apart, at `offset` into
  // buffer view `view`: checked to lie inside the view and the view inside its buffer.
  const unsigned char* range(int view, size_t offset, size_t count, size_t element_size, size_t stride,
                             const std::string& what) const;

  const tinygltf::Model& model_;
  std::string what_;
  mutable size_t elements_read_ = 0;
};

}  // namespace stylrun::gltf
