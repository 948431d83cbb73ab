#include "reader/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "diag/utf8.h"
#include "stylc/diagnostics.h"
#include "stylc/source.h"

namespace stylc {

std::string SNode::describe() const {
  switch (kind) {
    case Kind::Null: return "nothing";
    case Kind::Scalar: return quoted ? "a string" : "'" + scalar + "'";
    case Kind::Sequence: return items.empty() ? "an empty list" : "a list";
    case Kind::Map: return "a mapping";
  }
  return "?";
}

namespace {

struct Converter {
  const Source& source;
  Diagnostics& diags;
  const ReadLimits& limits;
  size_t nodes = 0;
  bool failed = false;

  Span span_of(const YAML::Mark& m, size_t length = 1) const {
    if (m.line < 0 || m.column < 0) return Span{};
    return Span{static_cast<uint32_t>(m.line + 1), static_cast<uint32_t>(m.column + 1),
                static_cast<uint32_t>(std::max<size_t>(length, 1))};
  }

  SNode convert(const YAML::Node& node, int depth) {
    SNode out;
    out.span = span_of(node.Mark());
    if (failed) return out;
    if (++nodes > limits.max_nodes) {
      diags.error(out.span, "document too large: more than " + std::to_string(limits.max_nodes) +
                                " nodes (after expanding aliases)");
      failed = true;
      return out;
    }
    if (depth > limits.max_depth) {
      diags.error(out.span, "nesting too deep: more than " + std::to_string(limits.max_depth) + " levels");
      failed = true;
      return out;
    }
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        out.kind = SNode::Kind::Null;
        break;
      case YAML::NodeType::Scalar: {
        out.kind = SNode::Kind::Scalar;
        out.scalar = node.Scalar();
        // yaml-cpp tags plain scalars "?" and quoted or block scalars "!".
        out.quoted = node.Tag() == "!";
        size_t off = source.offset(out.span.line, out.span.column);
        char first = off < source.text().size() ? source.text()[off] : '\0';
        out.text_column = out.span.column + ((first == '"' || first == '\'') ? 1 : 0);
        out.single_line = first != '|' && first != '>' && out.scalar.find('\n') == std::string::npos &&
                          off + out.scalar.size() <= source.text().size() &&
                          source.line(out.span.line).size() + 1 >= out.text_column + out.scalar.size();
        const size_t quotes = out.text_column > out.span.column ? 2 : 0;
        out.span.length = static_cast<uint32_t>(std::max<size_t>(1, out.single_line ? out.scalar.size() + quotes : 1));
        break;
      }
      case YAML::NodeType::Sequence:
        out.kind = SNode::Kind::Sequence;
        for (const auto& item : node) {
          out.items.push_back(convert(item, depth + 1));
          if (failed) break;
        }
        break;
      case YAML::NodeType::Map:
        out.kind = SNode::Kind::Map;
        for (const auto& kv : node) {
          SNode key = convert(kv.first, depth + 1);
          SNode value = convert(kv.second, depth + 1);
          // `key:` with nothing after it: yaml-cpp marks the next line; the key is what to show.
          if (value.is_null()) value.span = key.span;
          out.entries.emplace_back(std::move(key), std::move(value));
          if (failed) break;
        }
        break;
    }
    return out;
  }
};

// Counts the documents of a file before anything is built. yaml-cpp 0.7 (Debian 12) does not
// consume a ',' that starts a document outside any flow collection: each HandleNextDocument()
// returns one more empty document at the same place, and YAML::LoadAll() never returns, filling
// memory (found by the fuzzer: a style file ","). A document that starts where the previous one
// started is that stall (each of those documents holds one null node, so nodes tell nothing).
struct DocumentCounter : YAML::EventHandler {
  size_t documents = 0;
  YAML::Mark start, second_root;  // where the last document starts; the second's first node
  bool has_node = false, stalled = false;

  void OnDocumentStart(const YAML::Mark& m) override {
    if (documents > 0 && m.pos == start.pos) stalled = true;
    ++documents;
    start = m;
    has_node = false;
  }
  void OnDocumentEnd() override {}
  void node(const YAML::Mark& m) {
    if (!has_node && documents == 2) second_root = m;
    has_node = true;
  }
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}
};

// 1-based line and byte column of an offset.
Span span_at(const std::string& text, size_t offset) {
  Span span{1, 1, 1};
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++span.line;
      span.column = 1;
    } else {
      ++span.column;
    }
  }
  return span;
}

std::string parser_message(const YAML::Exception& e) {
  // yaml-cpp prefixes "yaml-cpp: error at line L, column C: "; keep only the message.
  std::string msg = e.msg;
  if (!msg.empty()) msg[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(msg[0])));
  return "malformed YAML: " + msg;
}

}  // namespace

std::optional<SNode> read_yaml(const Source& source, Diagnostics& diags, const ReadLimits& limits) {
  if (size_t bad = first_invalid_utf8(source.text()); bad != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(source.text()[bad]));
    diags.error(span_at(source.text(), bad), std::string("a style file is UTF-8 text; byte ") + hex +
                                                 " here is not valid UTF-8");
    return std::nullopt;
  }
  DocumentCounter counter;
  YAML::Node doc;
  try {
    std::istringstream in(source.text());
    YAML::Parser parser(in);
    while (!counter.stalled && parser.HandleNextDocument(counter)) {
    }
    // Only now is it safe to build nodes: one document (or none), and no stall.
    if (counter.documents == 1) doc = YAML::Load(source.text());
  } catch (const YAML::Exception& e) {
    Span span;
    if (e.mark.line >= 0) span = Span{static_cast<uint32_t>(e.mark.line + 1), static_cast<uint32_t>(e.mark.column + 1), 1};
    // At the end of the file the parser points past the last line: show the last line instead.
    while (span.line > 1 && (span.line > source.line_count() || (source.line(span.line).empty() && span.column == 1))) {
      --span.line;
      span.column = static_cast<uint32_t>(source.line(span.line).size()) + 1;
    }
    diags.error(span, parser_message(e));
    return std::nullopt;
  }
  Converter c{source, diags, limits};
  if (counter.stalled) {
    const size_t at = static_cast<size_t>(std::max(counter.start.pos, 0));
    const char what = at < source.text().size() ? source.text()[at] : ' ';
    std::string message = "malformed YAML: unexpected ";
    message += std::isgraph(static_cast<unsigned char>(what)) ? "'" + std::string(1, what) + "'" : "character";
    if (what == ',') message += " outside a flow collection ([...] or {...})";
    diags.error(c.span_of(counter.start), message);
    return std::nullopt;
  }
  if (counter.documents == 0) {
    diags.error(Span{1, 1, 1}, "empty style file: expected a mapping with 'stylc: 1' and 'layers'");
    return std::nullopt;
  }
  if (counter.documents > 1) {
    diags.error(c.span_of(counter.second_root),
                "a style file holds one YAML document, found " + std::to_string(counter.documents));
    return std::nullopt;
  }
  SNode root;
  try {
    root = c.convert(doc, 0);
  } catch (const YAML::Exception& e) {
    diags.error(Span{}, parser_message(e));
    return std::nullopt;
  }
  if (c.failed) return std::nullopt;
  if (!root.is_map()) {
    Span span = root.span.valid() ? root.span : Span{1, 1, 1};
    diags.error(span, "a style file is a mapping with 'stylc: 1' and 'layers', got " + root.describe());
    return std::nullopt;
  }
  return root;
}

}  // namespace stylc
