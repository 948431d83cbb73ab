#pragma once
// The syntax tree of a style file: YAML's structure with a source span on every node, so the
// resolver can point at any key or value. It is independent of the YAML library.
#include <string>
#include <utility>
#include <vector>

#include "stylc/span.h"

namespace stylc {

struct SEntry;

struct SNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  Span span;
  std::string scalar;       // Scalar text as YAML delivers it (escapes resolved)
  bool quoted = false;      // "..." or '...' or a block scalar: always a string, never a number
  uint32_t text_column = 0; // column of the scalar's first character of content (after a quote)
  bool single_line = true;  // the scalar's text sits on one source line (columns inside it are exact)
  std::vector<SNode> items;                       // Sequence
  std::vector<SEntry> entries;                    // Map, in file order, duplicates kept

  bool is_scalar() const { return kind == Kind::Scalar; }
  bool is_map() const { return kind == Kind::Map; }
  bool is_sequence() const { return kind == Kind::Sequence; }
  bool is_null() const { return kind == Kind::Null; }
  // "a string", "a list", "a mapping", "nothing": for "expected X, got Y" messages.
  std::string describe() const;
};

// One key: value of a map. Not std::pair<SNode, SNode>: a pair of a still incomplete type inside
// SNode is undefined behaviour that libstdc++ rejects under clang (the fuzz build).
struct SEntry {
  SNode first;   // the key
  SNode second;  // the value
  SEntry(SNode key, SNode value) : first(std::move(key)), second(std::move(value)) {}
};

}  // namespace stylc
