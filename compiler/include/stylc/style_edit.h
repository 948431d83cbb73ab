#pragma once
// Edits of a style file's text, for an editor (stylrun --serve's page, docs/live.md). An edit
// replaces only the text of one value, found through the reader's spans, so the user's comments,
// layout and every other byte stay as they were. Values are typed (a number, a colour, a word, a
// boolean) and spelled by this module: no text from the caller reaches the file. Every result is
// read back and compared with the tree the edit should give before it is returned.
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace stylc {

using EditPathStep = std::variant<std::string, size_t>;  // a mapping's key, or a list's index
using EditPath = std::vector<EditPathStep>;

struct EditValue {
  enum class Kind { Number, Color, Word, Boolean };
  Kind kind = Kind::Number;
  double number = 0;  // Number: finite
  std::string text;   // Color: "#rrggbb" or "#rrggbbaa"; Word: a name such as a blend mode
  bool boolean = false;
};

struct StyleEdit {
  enum class Op { Set, Move };
  Op op = Op::Set;
  // Set: the value to replace (when the last step is a key the mapping lacks, the key is added);
  // Move: the list whose item `from` moves to index `to`.
  EditPath path;
  EditValue value;
  size_t from = 0, to = 0;
};

// `layers[1].opacity`, for messages.
std::string edit_path_text(const EditPath& path);

// The text with the edit made, or nullopt with `error` saying why it cannot be: the text does not
// parse, the path names nothing, the value is invalid, or it is written in a form this module does
// not rewrite (a block list as a colour, a flow list of layers to reorder).
std::optional<std::string> apply_style_edit(const std::string& text, const StyleEdit& edit, std::string& error);

// What an editor shows and edits of a style file, read from its text alone (not resolved: a style
// with a semantic error still has an outline). Values written in another form than the format's
// are left out (nullopt), and the compile's diagnostics say what is wrong with them.
struct OutlineStop {
  std::optional<double> position;
  bool color = false;           // a colour (RGBA) or a number (value[0])
  std::optional<double> value[4];
};
struct OutlineMap {
  std::string name;
  std::string interpolation;     // as written, "linear" when absent
  bool from_image = false;       // `image:`: no stops to edit
  std::vector<OutlineStop> stops;
};
struct OutlineLayer {
  std::string name;              // as written, or layerN by position as the format names it
  std::string blend = "normal";
  std::optional<double> opacity = 1.0;
  std::optional<bool> enabled = true;
  std::string color_map, value_map;
};
struct StyleOutline {
  std::vector<OutlineLayer> layers;
  std::vector<OutlineMap> maps;
};
std::optional<StyleOutline> outline_style(const std::string& text, std::string& error);

}  // namespace stylc
