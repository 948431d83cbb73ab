#pragma once
// Where a syntax node's text lies in its file, in bytes: what an edit may replace, move or
// insert beside. The reader's spans give where a node starts; these find where it ends, and say
// nothing (nullopt) for a form whose end they cannot be sure of, so an edit is refused rather
// than guessed.
#include <optional>
#include <string>
#include <vector>

#include "reader/syntax.h"
#include "stylc/source.h"

namespace stylc::edit {

struct Extent {
  size_t begin = 0, end = 0;  // [begin, end)
};

// A scalar on one line, its quotes included, or a flow collection from its bracket to the
// matching one. Nullopt for a block collection, a block scalar or a scalar over several lines.
std::optional<Extent> value_extent(const Source& src, const SNode& node);

// Whole lines of each item of a block list (`- ...` lines at one column), so that items can be
// moved without touching their text: item i runs from its dash line, or the comments at the
// dash's column just above it, to where item i+1 starts; the last one to its last line indented
// deeper than the dash. Nullopt unless every item starts on its own dash line.
std::optional<std::vector<Extent>> block_list_items(const Source& src, const SNode& list);

// Where a new `key: value` goes in a mapping: for a block mapping, the start of the line after
// its last entry that sits on one line, indented as the keys are; for a flow mapping, right after
// its '{'. Nullopt when no such place is certain.
struct Insertion {
  size_t at = 0;
  bool flow = false;
  std::string indent;  // block: the keys' indentation
};
std::optional<Insertion> mapping_insertion(const Source& src, const SNode& map);

// "\r\n" when the file's first line ends so, else "\n": inserted lines keep the file's endings.
std::string line_ending(const std::string& text);

}  // namespace stylc::edit
