#include "reader/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include "diag/diagnostics.h"
#include "diag/source.h"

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

std::string parser_message(const YAML::Exception& e) {
  // yaml-cpp prefixes "yaml-cpp: error at line L, column C: "; keep only the message.
  std::string msg = e.msg;
  if (!msg.empty()) msg[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(msg[0])));
  return "malformed YAML: " + msg;
}

}  // namespace

std::optional<SNode> read_yaml(const Source& source, Diagnostics& diags, const ReadLimits& limits) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(source.text());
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
  if (docs.empty()) {
    diags.error(Span{1, 1, 1}, "empty style file: expected a mapping with 'stylc: 1' and 'layers'");
    return std::nullopt;
  }
  if (docs.size() > 1) {
    Converter c{source, diags, limits};
    diags.error(c.span_of(docs[1].Mark()), "a style file holds one YAML document, found " + std::to_string(docs.size()));
    return std::nullopt;
  }
  Converter c{source, diags, limits};
  SNode root;
  try {
    root = c.convert(docs[0], 0);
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
