// The IR text parser: print()'s output back into a module, so transform tests can be written as
// IR text in, IR text out, and a module can be built without a style. It checks the syntax and
// that names resolve; the invariants are verify()'s job.
#include <charconv>
#include <map>

#include "ir/ir_text.h"
#include "stylc/ir.h"

namespace stylc::ir {
namespace {

struct Token {
  enum class Kind { Word, String, Punct, End } kind = Kind::End;
  std::string text;
  size_t column = 0;  // 1-based
};

struct ParseError {
  size_t column;
  std::string message;
};

// One line's tokens. Words are runs of anything but spaces, quotes and the punctuation
// `, ( ) [ ] : ; =`; a `;` outside a string starts the span comment.
class Line {
 public:
  Line(std::string_view text) {
    size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
      } else if (c == ';') {
        comment_ = text.substr(i + 1);
        comment_column_ = i + 2;
        break;
      } else if (c == '\'') {
        tokens_.push_back(string_token(text, i));
      } else if (std::string_view(",()[]:=").find(c) != std::string_view::npos) {
        tokens_.push_back({Token::Kind::Punct, std::string(1, c), i + 1});
        ++i;
      } else {
        const size_t start = i;
        while (i < text.size() && std::string_view(" \t\r,()[]:;='").find(text[i]) == std::string_view::npos) ++i;
        tokens_.push_back({Token::Kind::Word, std::string(text.substr(start, i - start)), start + 1});
      }
    }
    end_column_ = text.size() + 1;
  }

  bool done() const { return next_ >= tokens_.size(); }
  const Token& peek() const {
    static const Token end;
    return done() ? end : tokens_[next_];
  }
  // Whether the token `ahead` places on is a node reference.
  bool peek_is_node(size_t ahead) const {
    const size_t i = next_ + ahead;
    return i < tokens_.size() && tokens_[i].kind == Token::Kind::Word && tokens_[i].text[0] == '%';
  }
  size_t column() const { return done() ? end_column_ : tokens_[next_].column; }
  [[noreturn]] void fail(const std::string& message) const { throw ParseError{column(), message}; }

  Token take() {
    if (done()) fail("unexpected end of line");
    return tokens_[next_++];
  }
  bool accept(std::string_view word) {
    if (done() || tokens_[next_].kind == Token::Kind::String || tokens_[next_].text != word) return false;
    ++next_;
    return true;
  }
  void expect(std::string_view word) {
    if (!accept(word)) fail("expected '" + std::string(word) + "'");
  }
  std::string word() {
    if (peek().kind != Token::Kind::Word) fail("expected a word");
    return take().text;
  }
  // A plain or quoted name.
  std::string name() {
    if (peek().kind == Token::Kind::String) return take().text;
    return word();
  }
  std::string string() {
    if (peek().kind != Token::Kind::String) fail("expected a quoted string");
    return take().text;
  }
  double number() {
    const size_t col = column();
    const std::string w = word();
    double v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) throw ParseError{col, "expected a number, got '" + w + "'"};
    return v;
  }
  int integer() {
    const size_t col = column();
    const std::string w = word();
    int v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) throw ParseError{col, "expected an integer, got '" + w + "'"};
    return v;
  }
  uint32_t unsigned_integer() {
    const size_t col = column();
    const std::string w = word();
    uint32_t v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) throw ParseError{col, "expected a line or column, got '" + w + "'"};
    return v;
  }
  NodeId node_ref(size_t count) {
    const size_t col = column();
    const std::string w = word();
    if (w.size() < 2 || w[0] != '%') throw ParseError{col, "expected a node %N, got '" + w + "'"};
    unsigned long v = 0;
    auto [p, ec] = std::from_chars(w.data() + 1, w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) throw ParseError{col, "bad node '" + w + "'"};
    if (v >= count) throw ParseError{col, "node " + w + " is not defined yet"};
    return static_cast<NodeId>(v);
  }
  void end() {
    if (!done()) fail("unexpected '" + peek().text + "'");
  }
  // The `; LINE:COL` comment, if any.
  Span span() const {
    Span s;
    const std::string_view c = comment_;
    const size_t colon = c.find(':');
    if (colon == std::string_view::npos) return s;
    auto digits = [](std::string_view t, uint32_t& out) {
      while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
      while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
      auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
      return ec == std::errc() && p == t.data() + t.size();
    };
    uint32_t line = 0, col = 0;
    if (!digits(c.substr(0, colon), line) || !digits(c.substr(colon + 1), col))
      throw ParseError{comment_column_, "expected '; LINE:COL'"};
    s.line = line;
    s.column = col;
    return s;
  }

 private:
  static Token string_token(std::string_view text, size_t& i) {
    Token t{Token::Kind::String, "", i + 1};
    for (++i; i < text.size() && text[i] != '\''; ++i) {
      char c = text[i];
      if (c == '\\' && i + 1 < text.size()) {
        const char e = text[++i];
        if (e == 'n') c = '\n';
        else if (e == 'r') c = '\r';
        else if (e == 't') c = '\t';
        else if (e == 'x') {
          unsigned v = 0;
          auto [p, ec] = i + 2 < text.size() ? std::from_chars(text.data() + i + 1, text.data() + i + 3, v, 16)
                                             : std::from_chars_result{nullptr, std::errc::invalid_argument};
          if (ec != std::errc() || p != text.data() + i + 3) throw ParseError{i, "bad \\x escape (two hex digits)"};
          c = static_cast<char>(v);
          i += 2;
        } else {
          c = e;
        }
      }
      t.text += c;
    }
    if (i >= text.size()) throw ParseError{t.column, "unterminated string"};
    ++i;
    return t;
  }

  std::vector<Token> tokens_;
  size_t next_ = 0;
  std::string_view comment_;
  size_t comment_column_ = 0;
  size_t end_column_ = 1;
};

template <size_t N>
int keyword(Line& line, const char* const (&names)[N], const char* what) {
  const size_t col = line.column();
  const std::string w = line.word();
  for (size_t i = 0; i < N; ++i)
    if (w == names[i]) return static_cast<int>(i);
  throw ParseError{col, std::string("unknown ") + what + " '" + w + "'"};
}

Color color(Line& line) {
  if (!line.accept("(")) {
    const double v = line.number();
    return {v, v, v, 1};
  }
  Color c{};
  for (int i = 0; i < 4; ++i) {
    if (i) line.expect(",");
    c[i] = line.number();
  }
  line.expect(")");
  return c;
}

class Parser {
 public:
  Module run(std::string_view text) {
    size_t line_no = 0;
    while (!text.empty()) {
      const size_t nl = text.find('\n');
      const std::string_view raw = text.substr(0, nl);
      text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
      ++line_no;
      try {
        Line line(raw);
        if (line.done()) continue;
        statement(line);
      } catch (const ParseError& e) {
        throw std::pair<size_t, ParseError>(line_no, e);
      }
    }
    return std::move(m_);
  }

 private:
  void statement(Line& line) {
    const size_t col = line.column();
    if (line.peek().kind == Token::Kind::Word && line.peek().text[0] == '%') return node(line);
    const std::string w = line.word();
    if (w == "style") m_.name = line.string();
    else if (w == "quality") quality(line);
    else if (w == "light") light(line);
    else if (w == "param") param(line);
    else if (w == "map") map(line);
    else if (w == "noise") noise(line);
    else if (w == "layer") return layer(line);
    else throw ParseError{col, "unknown statement '" + w + "'"};
    line.end();
  }

  void quality(Line& line) {
    while (!line.done()) {
      const size_t col = line.column();
      std::string setting = line.word();
      line.expect("=");
      setting += "=" + line.word();
      std::string error;
      if (!apply_quality_setting(setting, m_.quality, error)) throw ParseError{col, error};
    }
  }

  void light(Line& line) {
    Light l;
    l.name = declare(line, lights_, m_.lights.size(), "light");
    line.expect("direction");
    for (double& d : l.direction) d = line.number();
    line.expect("intensity");
    l.intensity = line.number();
    l.span = line.span();
    m_.lights.push_back(std::move(l));
  }

  void param(Line& line) {
    Param p;
    p.name = declare(line, params_, m_.params.size(), "param");
    p.value = line.number();
    p.span = line.span();
    m_.params.push_back(std::move(p));
  }

  void map(Line& line) {
    Map map;
    map.name = declare(line, maps_, m_.maps.size(), "map");
    static const char* const kKinds[] = {"value", "color"};
    map.kind = static_cast<MapKind>(keyword(line, kKinds, "map kind"));
    map.interpolation = static_cast<Interpolation>(keyword(line, text::kInterpolations, "interpolation"));
    line.expect("resolution");
    map.resolution = line.integer();
    map.resolution_set = true;
    if (line.accept("image")) {
      map.image = map.image_path = line.string();
      line.expect("row");
      map.row = line.integer();
    } else {
      line.expect("stops");
      if (!line.done() && line.peek().text != "paint") {
        do {
          MapStop s;
          s.position = line.number();
          s.value = color(line);
          map.stops.push_back(s);
        } while (line.accept(","));
      }
    }
    while (line.accept("paint")) {
      PaintOp p;
      static const char* const kTools[] = {"flat", "gradient", "blur"};
      p.tool = static_cast<PaintOp::Tool>(keyword(line, kTools, "paint tool"));
      line.expect("[");
      p.from_param = line.number();
      line.expect(",");
      p.to_param = line.number();
      line.expect("]");
      if (p.tool == PaintOp::Tool::Flat) p.value = color(line);
      if (p.tool == PaintOp::Tool::Gradient) {
        p.from = color(line);
        p.to = color(line);
      }
      if (p.tool == PaintOp::Tool::Blur) {
        line.expect("sigma");
        p.sigma = line.number();
      }
      map.paint.push_back(p);
    }
    map.span = line.span();
    m_.maps.push_back(std::move(map));
  }

  void noise(Line& line) {
    Noise n;
    n.name = declare(line, noises_, m_.noises.size(), "noise");
    static const char* const kTypes[] = {"gradient", "cellular"};
    n.type = static_cast<Noise::Type>(keyword(line, kTypes, "noise type"));
    line.expect("frequency");
    n.frequency = line.number();
    line.expect("octaves");
    n.octaves = line.integer();
    line.expect("lacunarity");
    n.lacunarity = line.number();
    line.expect("gain");
    n.gain = line.number();
    line.expect("amplitude");
    n.amplitude = line.number();
    line.expect("regularity");
    n.regularity = line.number();
    line.expect("seed");
    n.seed = line.integer();
    if (line.accept("space")) {
      static const char* const kSpaces[] = {"object", "model", "screen"};
      n.space = static_cast<Noise::Space>(keyword(line, kSpaces, "noise space"));
    }
    if (line.accept("lic")) {
      Lic lic;
      static const char* const kFields[] = {"gradient", "tangent"};
      lic.field = static_cast<Lic::Field>(keyword(line, kFields, "lic field"));
      line.expect("rotate");
      lic.rotate = line.integer();
      line.expect("length");
      lic.length = line.number();
      line.expect("steps");
      lic.steps = line.integer();
      n.lic = lic;
    }
    n.span = line.span();
    m_.noises.push_back(std::move(n));
  }

  // %N = OP [constant] [%a, %b, ...] [, REF] [, scale S] [width W]
  void node(Line& line) {
    const size_t col = line.column();
    const std::string id = line.word();
    if (id != "%" + std::to_string(m_.nodes.size()))
      throw ParseError{col, "expected %" + std::to_string(m_.nodes.size()) + " (nodes are numbered in order), got " + id};
    line.expect("=");
    const size_t op_col = line.column();
    const std::string op = line.word();
    const auto found = find_op(op);
    if (!found) throw ParseError{op_col, "unknown operation '" + op + "'"};
    Node n;
    n.op = *found;
    const OpInfo& info = op_info(n.op);
    if (n.op == Op::Const) n.value = line.number();
    bool first = true;
    while (line.peek_is_node(first ? 0 : 1)) {
      if (!first) line.expect(",");
      n.args.push_back(line.node_ref(m_.nodes.size()));
      first = false;
    }
    if (info.ref != RefKind::None) {
      if (!first) line.expect(",");
      first = false;
      n.ref = reference(line, info.ref);
    }
    if (n.op == Op::Offset) {
      line.expect(",");
      line.expect("scale");
      n.value = line.number();
    }
    if (n.op == Op::Outside) {
      line.expect("width");
      n.value = line.number();
    }
    line.end();
    n.span = line.span();
    m_.nodes.push_back(std::move(n));
  }

  // layer 'NAME' [(L:C)]: %N color_map MAP|grey blend MODE opacity O [disabled] [extend W]
  void layer(Line& line) {
    Layer l;
    l.name = line.string();
    if (line.accept("(")) {
      l.span.line = line.unsigned_integer();
      line.expect(":");
      l.span.column = line.unsigned_integer();
      line.expect(")");
    }
    line.expect(":");
    l.behavior = line.node_ref(m_.nodes.size());
    line.expect("color_map");
    const bool quoted = line.peek().kind == Token::Kind::String;
    const size_t col = line.column();
    const std::string map = line.name();
    if (quoted || map != "grey") l.color_map = lookup(maps_, map, col, "map");
    line.expect("blend");
    l.blend = static_cast<BlendMode>(keyword(line, text::kBlends, "blend mode"));
    line.expect("opacity");
    l.opacity = line.number();
    if (line.accept("disabled")) l.enabled = false;
    if (line.accept("extend")) l.extend = line.number();
    line.end();
    m_.layers.push_back(std::move(l));
  }

  int reference(Line& line, RefKind kind) {
    const size_t col = line.column();
    const std::string name = line.name();
    switch (kind) {
      case RefKind::Light: return lookup(lights_, name, col, "light");
      case RefKind::Map: return lookup(maps_, name, col, "map");
      case RefKind::Noise: return lookup(noises_, name, col, "noise");
      case RefKind::None: break;
    }
    return -1;
  }

  static std::string declare(Line& line, std::map<std::string, int>& names, size_t index, const char* kind) {
    const size_t col = line.column();
    std::string name = line.name();
    if (!names.emplace(name, static_cast<int>(index)).second)
      throw ParseError{col, std::string(kind) + " '" + name + "' declared twice"};
    return name;
  }

  static int lookup(const std::map<std::string, int>& names, const std::string& name, size_t col, const char* kind) {
    auto it = names.find(name);
    if (it == names.end()) throw ParseError{col, std::string("unknown ") + kind + " '" + name + "'"};
    return it->second;
  }

  Module m_;
  std::map<std::string, int> lights_, params_, maps_, noises_;
};

}  // namespace

std::optional<Module> parse(std::string_view text, std::string& error) {
  try {
    return Parser().run(text);
  } catch (const std::pair<size_t, ParseError>& e) {
    error = std::to_string(e.first) + ":" + std::to_string(e.second.column) + ": " + e.second.message;
    return std::nullopt;
  }
}

}  // namespace stylc::ir
