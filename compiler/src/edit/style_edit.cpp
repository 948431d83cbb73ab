// Edits of a style file's text (stylc/style_edit.h): find the node through the reader's spans,
// spell the typed value, splice it in, then read the result back and compare it with the tree
// the edit should give. Only that comparison lets a result out, so an edit can never leave a
// file that no longer parses or that changed anywhere else.
#include "stylc/style_edit.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "edit/text_extent.h"
#include "reader/yaml_reader.h"
#include "stylc/diagnostics.h"
#include "stylc/source.h"

namespace stylc {
namespace {

using edit::Extent;

std::optional<SNode> parse(const std::string& text, std::string& error) {
  Source src("style", text);
  Diagnostics diags;
  auto root = read_yaml(src, diags);
  if (!root) {
    const auto& d = diags.all();
    error = d.empty() ? "the style does not parse"
                      : "the style does not parse (line " + std::to_string(d.front().span.line) + ": " + d.front().message + ")";
  }
  return root;
}

// The tree as text, for comparing two trees: kinds, scalars and quoting, mappings in key order
// (an inserted key may land anywhere among its siblings).
std::string canonical(const SNode& n) {
  switch (n.kind) {
    case SNode::Kind::Null: return "~";
    case SNode::Kind::Scalar: return (n.quoted ? "q" : "p") + std::to_string(n.scalar.size()) + ":" + n.scalar;
    case SNode::Kind::Sequence: {
      std::string s = "[";
      for (const SNode& i : n.items) s += canonical(i) + ",";
      return s + "]";
    }
    case SNode::Kind::Map: {
      std::vector<std::string> entries;
      for (const SEntry& e : n.entries) entries.push_back(canonical(e.first) + "=" + canonical(e.second));
      std::sort(entries.begin(), entries.end());
      std::string s = "{";
      for (const std::string& e : entries) s += e + ",";
      return s + "}";
    }
  }
  return "?";
}

SNode scalar(std::string text, bool quoted) {
  SNode n;
  n.kind = SNode::Kind::Scalar;
  n.scalar = std::move(text);
  n.quoted = quoted;
  return n;
}

bool is_hex_color(const std::string& s) {
  if (s.size() != 7 && s.size() != 9) return false;
  if (s[0] != '#') return false;
  return std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

bool is_word(const std::string& s) {
  if (s.empty() || s.size() > 64 || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// The value as YAML text and as the node a reader makes of it; nullopt (and why) for a value
// this module will not write.
std::optional<std::pair<std::string, SNode>> spell(const EditValue& v, std::string& error) {
  switch (v.kind) {
    case EditValue::Kind::Number: {
      if (!std::isfinite(v.number)) {
        error = "a number must be finite";
        return std::nullopt;
      }
      // Six significant digits: what a slider can mean, and no 0.30000000000000004 in a file.
      char buf[32];
      auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v.number == 0 ? 0.0 : v.number, std::chars_format::general, 6);
      if (ec != std::errc()) {
        error = "a number this module cannot write";
        return std::nullopt;
      }
      std::string s(buf, p);
      return std::pair{s, scalar(s, false)};
    }
    case EditValue::Kind::Color:
      if (!is_hex_color(v.text)) {
        error = "a colour is \"#rrggbb\" or \"#rrggbbaa\"";
        return std::nullopt;
      }
      return std::pair{"\"" + v.text + "\"", scalar(v.text, true)};
    case EditValue::Kind::Word:
      if (!is_word(v.text)) {
        error = "a word is a name of letters, digits and '_' (at most 64)";
        return std::nullopt;
      }
      return std::pair{v.text, scalar(v.text, false)};
    case EditValue::Kind::Boolean: {
      const std::string s = v.boolean ? "true" : "false";
      return std::pair{s, scalar(s, false)};
    }
  }
  return std::nullopt;
}

struct Found {
  SNode* node = nullptr;    // the value at the path (Set: null when the last key is missing)
  SNode* parent = nullptr;  // the mapping or list holding it
};

// Walks `path` in `root`; `missing_last_key_ok` lets a mapping lack the last key (an insertion).
std::optional<Found> walk(SNode& root, const EditPath& path, bool missing_last_key_ok, std::string& error) {
  if (path.empty() || path.size() > 16) {
    error = "an edit path has 1 to 16 steps";
    return std::nullopt;
  }
  SNode* at = &root;
  SNode* parent = nullptr;
  for (size_t i = 0; i < path.size(); ++i) {
    const EditPath prefix(path.begin(), path.begin() + static_cast<long>(i) + 1);
    parent = at;
    if (const auto* key = std::get_if<std::string>(&path[i])) {
      if (!at->is_map()) {
        error = edit_path_text(EditPath(path.begin(), path.begin() + static_cast<long>(i))) + " is not a mapping";
        return std::nullopt;
      }
      SNode* next = nullptr;
      for (SEntry& e : at->entries)
        if (e.first.is_scalar() && e.first.scalar == *key) {
          if (next) {
            error = edit_path_text(prefix) + " is written twice";
            return std::nullopt;
          }
          next = &e.second;
        }
      if (!next) {
        if (missing_last_key_ok && i + 1 == path.size()) return Found{nullptr, parent};
        error = edit_path_text(prefix) + " is not in the file";
        return std::nullopt;
      }
      at = next;
    } else {
      const size_t index = std::get<size_t>(path[i]);
      if (!at->is_sequence() || index >= at->items.size()) {
        error = edit_path_text(prefix) + " is not in the file";
        return std::nullopt;
      }
      at = &at->items[index];
    }
  }
  return Found{at, parent};
}

std::optional<std::string> set_value(const std::string& text, const Source& src, SNode& expected, const StyleEdit& edit,
                                     std::string& error) {
  const auto spelled = spell(edit.value, error);
  if (!spelled) return std::nullopt;
  const auto found = walk(expected, edit.path, true, error);
  if (!found) return std::nullopt;
  const std::string where = edit_path_text(edit.path);
  if (found->node) {
    const auto extent = edit::value_extent(src, *found->node);
    if (!extent) {
      error = where + " is written over several lines or as a block; this editor rewrites only values on one line";
      return std::nullopt;
    }
    *found->node = spelled->second;
    return text.substr(0, extent->begin) + spelled->first + text.substr(extent->end);
  }
  const std::string& key = std::get<std::string>(edit.path.back());
  if (!is_word(key)) {
    error = "'" + key + "' is not a key this editor adds";
    return std::nullopt;
  }
  const auto place = edit::mapping_insertion(src, *found->parent);
  if (!place) {
    error = "no line of " + edit_path_text(EditPath(edit.path.begin(), edit.path.end() - 1)) +
            " to add '" + key + "' after: write it by hand";
    return std::nullopt;
  }
  found->parent->entries.emplace_back(scalar(key, false), spelled->second);
  const std::string entry = key + ": " + spelled->first;
  if (place->flow) {
    const bool empty = found->parent->entries.size() == 1;
    return text.substr(0, place->at) + " " + entry + (empty ? " " : ",") + text.substr(place->at);
  }
  const std::string eol = edit::line_ending(text);
  const std::string before = place->at == text.size() && !text.empty() && text.back() != '\n' ? eol : "";
  return text.substr(0, place->at) + before + place->indent + entry + eol + text.substr(place->at);
}

std::optional<std::string> move_item(const std::string& text, const Source& src, SNode& expected, const StyleEdit& edit,
                                     std::string& error) {
  const auto found = walk(expected, edit.path, false, error);
  if (!found) return std::nullopt;
  SNode& list = *found->node;
  const std::string where = edit_path_text(edit.path);
  if (!list.is_sequence() || edit.from >= list.items.size() || edit.to >= list.items.size()) {
    error = where + " has no item " + std::to_string(std::max(edit.from, edit.to));
    return std::nullopt;
  }
  const auto items = edit::block_list_items(src, list);
  if (!items) {
    error = where + " is not written as a block list ('- ' lines); this editor reorders only those";
    return std::nullopt;
  }
  std::vector<std::string> parts;
  for (const Extent& e : *items) parts.push_back(text.substr(e.begin, e.end - e.begin));
  const std::string eol = edit::line_ending(text);
  if (!parts.back().empty() && parts.back().back() != '\n') parts.back() += eol;
  auto move = [&](auto& v) {
    auto item = std::move(v[edit.from]);
    v.erase(v.begin() + static_cast<long>(edit.from));
    v.insert(v.begin() + static_cast<long>(edit.to), std::move(item));
  };
  move(parts);
  move(list.items);
  std::string out = text.substr(0, items->front().begin);
  for (const std::string& p : parts) out += p;
  return out + text.substr(items->back().end);
}

}  // namespace

std::string edit_path_text(const EditPath& path) {
  std::string s;
  for (const EditPathStep& step : path) {
    if (const auto* key = std::get_if<std::string>(&step)) s += (s.empty() ? "" : ".") + *key;
    else s += "[" + std::to_string(std::get<size_t>(step)) + "]";
  }
  return s.empty() ? "the file" : s;
}

std::optional<std::string> apply_style_edit(const std::string& text, const StyleEdit& edit, std::string& error) {
  auto root = parse(text, error);
  if (!root) return std::nullopt;
  const Source src("style", text);
  SNode expected = *root;
  const auto result = edit.op == StyleEdit::Op::Set ? set_value(text, src, expected, edit, error)
                                                    : move_item(text, src, expected, edit, error);
  if (!result) return std::nullopt;
  std::string reread_error;
  const auto reread = parse(*result, reread_error);
  if (!reread || canonical(*reread) != canonical(expected)) {
    error = "the edit of " + edit_path_text(edit.path) + " would change more than that value here (" +
            (reread ? "another value moved" : reread_error) + "); the file was left as it is";
    return std::nullopt;
  }
  return result;
}

}  // namespace stylc
