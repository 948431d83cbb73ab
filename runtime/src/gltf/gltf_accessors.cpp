#include "gltf/gltf_accessors.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "stylrun/error.h"

namespace stylrun::gltf {
namespace {

template <typename T>
T load(const unsigned char* src) {
  T value;
  std::memcpy(&value, src, sizeof(T));
  return value;
}

// a + b and a * b, or nothing when they wrap.
bool add(size_t a, size_t b, size_t& out) { return !__builtin_add_overflow(a, b, &out); }
bool mul(size_t a, size_t b, size_t& out) { return !__builtin_mul_overflow(a, b, &out); }

float to_float(int component_type, bool normalized, const unsigned char* src) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(src);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *src / 255.0f : *src;
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = load<int8_t>(src);
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const auto v = load<uint16_t>(src);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const auto v = load<int16_t>(src);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    default: return 0.0f;  // refused by element_size() before any read
  }
}

// An unsigned integer of one of the three index component types, or -1 for any other type.
int64_t to_index(int component_type, const unsigned char* src) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *src;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(src);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<uint32_t>(src);
    default: return -1;
  }
}

}  // namespace

void AccessorReader::fail(const std::string& message) const { throw Error(what_ + ": " + message); }

const tinygltf::Accessor& AccessorReader::accessor(int index, const std::string& semantic) const {
  if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size()) fail(semantic + " refers to a missing accessor");
  return model_.accessors[index];
}

size_t AccessorReader::count(int index, const std::string& semantic, size_t limit) const {
  const size_t n = accessor(index, semantic).count;
  if (n > limit) fail(semantic + " has " + std::to_string(n) + " elements, more than the " + std::to_string(limit) + " allowed");
  return n;
}

const unsigned char* AccessorReader::range(int view_index, size_t offset, size_t count, size_t element_size,
                                           size_t stride, const std::string& what) const {
  if (view_index < 0 || static_cast<size_t>(view_index) >= model_.bufferViews.size()) fail(what + " refers to a missing buffer view");
  const tinygltf::BufferView& view = model_.bufferViews[view_index];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size()) fail(what + " refers to a missing buffer");
  const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
  size_t view_end = 0, span = 0, end = 0;
  const bool fits = add(view.byteOffset, view.byteLength, view_end) && view_end <= data.size() &&
                    (count == 0 || (mul(stride, count - 1, span) && add(span, element_size, span))) &&
                    add(offset, span, end) && end <= view.byteLength;
  if (!fits) fail(what + " data lies outside its buffer (truncated or corrupt .bin?)");
  return data.data() + view.byteOffset + offset;
}

template <typename Fn>
void AccessorReader::visit(const tinygltf::Accessor& acc, const std::string& semantic, Fn&& fn) const {
  const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  if (component_size <= 0 || components <= 0) fail(semantic + " has an invalid accessor type");
  const size_t element_size = static_cast<size_t>(component_size) * components;
  if (acc.bufferView >= 0) {  // else: the spec's zeros, which the caller's vector already holds
    const size_t view_stride =
        static_cast<size_t>(acc.bufferView) < model_.bufferViews.size() ? model_.bufferViews[acc.bufferView].byteStride : 0;
    // A stride below the element would read each element overlapping the next: a wrong mesh, not
    // an error tinygltf reports (it checks only 4 <= byteStride <= 252).
    if (view_stride != 0 && view_stride < element_size)
      fail("accessors[" + std::to_string(&acc - model_.accessors.data()) + "].bufferView (" + semantic + "): bufferViews[" +
           std::to_string(acc.bufferView) + "].byteStride " + std::to_string(view_stride) +
           " is less than the accessor's element size, " + std::to_string(element_size) + " bytes");
    const size_t stride = view_stride ? view_stride : element_size;
    const unsigned char* base = range(acc.bufferView, acc.byteOffset, acc.count, element_size, stride, semantic);
    if constexpr (!std::is_null_pointer_v<std::decay_t<Fn>>)
      for (size_t e = 0; e < acc.count; ++e) fn(e, base + e * stride);
  }
  if (!acc.sparse.isSparse) return;
  const auto& sparse = acc.sparse;
  if (sparse.count < 0 || static_cast<size_t>(sparse.count) > acc.count)
    fail(semantic + " has a sparse count outside [0, " + std::to_string(acc.count) + "]");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) fail(semantic + " has a negative sparse byteOffset");
  const int index_size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(sparse.indices.componentType));
  if (to_index(sparse.indices.componentType, reinterpret_cast<const unsigned char*>("\0\0\0\0")) < 0)
    fail(semantic + " has sparse indices that are not unsigned integers");
  const auto n = static_cast<size_t>(sparse.count);
  const unsigned char* indices = range(sparse.indices.bufferView, static_cast<size_t>(sparse.indices.byteOffset), n,
                                       index_size, index_size, semantic + " sparse indices");
  const unsigned char* values = range(sparse.values.bufferView, static_cast<size_t>(sparse.values.byteOffset), n,
                                      element_size, element_size, semantic + " sparse values");
  if constexpr (std::is_null_pointer_v<std::decay_t<Fn>>) return;
  else for (size_t k = 0; k < n; ++k) {
    const int64_t e = to_index(sparse.indices.componentType, indices + k * index_size);
    if (e < 0 || static_cast<size_t>(e) >= acc.count)
      fail(semantic + " sparse index " + std::to_string(e) + " is out of range (" + std::to_string(acc.count) + " elements)");
    fn(static_cast<size_t>(e), values + k * element_size);
  }
}

std::vector<float> AccessorReader::floats(int index, int components, const std::string& semantic) const {
  const tinygltf::Accessor& acc = accessor(index, semantic);
  if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type)) != components)
    fail(semantic + " accessor has the wrong element type");
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  if (size <= 0 || acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || acc.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
    fail(semantic + " accessor has an unsupported component type");
  if (acc.count > kMaxElementsRead - std::min(elements_read_, kMaxElementsRead))
    fail(semantic + ": the file asks for more than " + std::to_string(kMaxElementsRead) + " accessor elements in all");
  elements_read_ += acc.count;
  visit(acc, semantic, nullptr);  // every range checked before the allocation
  std::vector<float> out(acc.count * static_cast<size_t>(components), 0.0f);
  visit(acc, semantic, [&](size_t element, const unsigned char* src) {
    for (int c = 0; c < components; ++c) out[element * components + c] = to_float(acc.componentType, acc.normalized, src + c * size);
  });
  return out;
}

std::vector<uint32_t> AccessorReader::indices(int index) const {
  const tinygltf::Accessor& acc = accessor(index, "indices");
  if (acc.type != TINYGLTF_TYPE_SCALAR) fail("index accessor is not SCALAR");
  if (to_index(acc.componentType, reinterpret_cast<const unsigned char*>("\0\0\0\0")) < 0)
    fail("index accessor has a non-integer component type");
  if (acc.count > kMaxElementsRead - std::min(elements_read_, kMaxElementsRead))
    fail("indices: the file asks for more than " + std::to_string(kMaxElementsRead) + " accessor elements in all");
  elements_read_ += acc.count;
  visit(acc, "indices", nullptr);  // every range checked before the allocation
  std::vector<uint32_t> out(acc.count, 0);
  visit(acc, "indices", [&](size_t element, const unsigned char* src) {
    out[element] = static_cast<uint32_t>(to_index(acc.componentType, src));
  });
  return out;
}

}  // namespace stylrun::gltf
