#pragma once
// Stage 1, read: style text to a syntax tree. Malformed YAML, several documents, and documents
// whose aliases expand without bound are reported here, located.
#include <optional>

#include "reader/syntax.h"

namespace stylc {

class Source;
class Diagnostics;

struct ReadLimits {
  size_t max_nodes = 100000;  // after alias expansion: a "billion laughs" file stops here
  int max_depth = 64;
};

std::optional<SNode> read_yaml(const Source& source, Diagnostics& diags, const ReadLimits& limits = {});

}  // namespace stylc
