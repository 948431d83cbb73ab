// Edits of a style file's text (stylc/style_edit.h): each changes exactly the bytes of its value,
// keeps comments and layout, and refuses what it cannot rewrite for sure.
#include "stylc/style_edit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reader/yaml_reader.h"
#include "resolve/resolver.h"
#include "stylc/diagnostics.h"
#include "stylc/source.h"

namespace stylc {
namespace {

StyleEdit set(EditPath path, EditValue value) {
  StyleEdit e;
  e.path = std::move(path);
  e.value = std::move(value);
  return e;
}
EditValue number(double v) { return {EditValue::Kind::Number, v, "", false}; }
EditValue color(std::string s) { return {EditValue::Kind::Color, 0, std::move(s), false}; }
EditValue word(std::string s) { return {EditValue::Kind::Word, 0, std::move(s), false}; }
EditValue boolean(bool b) { return {EditValue::Kind::Boolean, 0, "", b}; }
StyleEdit move_layer(size_t from, size_t to) {
  StyleEdit e;
  e.op = StyleEdit::Op::Move;
  e.path = {"layers"};
  e.from = from;
  e.to = to;
  return e;
}

std::string edited(const std::string& text, const StyleEdit& e) {
  std::string error;
  auto out = apply_style_edit(text, e, error);
  EXPECT_TRUE(out) << error;
  return out.value_or("");
}

std::string refused(const std::string& text, const StyleEdit& e) {
  std::string error;
  auto out = apply_style_edit(text, e, error);
  EXPECT_FALSE(out) << *out;
  return error;
}

std::optional<Style> resolve(const std::string& yaml) {
  Diagnostics d;
  Source src("t.yaml", yaml);
  auto root = read_yaml(src, d);
  if (!root) return std::nullopt;
  auto s = resolve_style(src, *root, "t", d);
  EXPECT_FALSE(d.has_errors()) << d.format(src);
  return s;
}

const std::string kStyle =
    "# a toon style\n"
    "stylc: 1\n"
    "lights:\n"
    "  key: { azimuth: 35, elevation: 40 }   # the sun\n"
    "maps:\n"
    "  ramp:\n"
    "    stops: [[0.0, \"#102030\"], [0.5, [0.0, 0.9, 1.0]], [1.0, \"#ffffff\"]]  # three bands\n"
    "    interpolation: constant\n"
    "  gloss: { stops: [[0.0, 0.0], [0.9, 1.0]] }\n"
    "layers:\n"
    "  # the base\n"
    "  - name: base\n"
    "    behavior: diffuse(key)\n"
    "    color_map: ramp\n"
    "  - name: shine   # the highlight\n"
    "    # comment inside\n"
    "    behavior: specular(key)\n"
    "    value_map: gloss\n"
    "    blend: add\n"
    "\n"
    "  - { name: rim, behavior: silhouette, opacity: 0.5 }\n"
    "quality: { map_resolution: 128 }\n";

TEST(StyleEdit, ReplacesOnlyTheStopPositionsText) {
  const std::string out = edited(kStyle, set({"maps", "ramp", "stops", size_t{2}, size_t{0}}, number(0.75)));
  std::string expected = kStyle;
  expected.replace(expected.find("[1.0, \"#ffffff\"]") + 1, 3, "0.75");
  EXPECT_EQ(out, expected);
  EXPECT_DOUBLE_EQ(resolve(out)->maps[0].stops[2].position, 0.75);
}

TEST(StyleEdit, ReplacesAListColourWithAHexString) {
  const std::string out = edited(kStyle, set({"maps", "ramp", "stops", size_t{1}, size_t{1}}, color("#00e6ff")));
  std::string expected = kStyle;
  expected.replace(expected.find("[0.0, 0.9, 1.0]"), 15, "\"#00e6ff\"");
  EXPECT_EQ(out, expected);
}

TEST(StyleEdit, ReplacesAWordAndABooleanInPlace) {
  std::string out = edited(kStyle, set({"layers", size_t{1}, "blend"}, word("screen")));
  std::string expected = kStyle;
  expected.replace(expected.find("blend: add") + 7, 3, "screen");
  EXPECT_EQ(out, expected);
  out = edited(kStyle, set({"layers", size_t{2}, "opacity"}, number(0.25)));
  EXPECT_NE(out.find("  - { name: rim, behavior: silhouette, opacity: 0.25 }\n"), std::string::npos);
}

TEST(StyleEdit, AddsAMissingKeyOnItsOwnLineIndentedAsItsSiblings) {
  const std::string out = edited(kStyle, set({"layers", size_t{0}, "opacity"}, number(0.5)));
  std::string expected = kStyle;
  expected.insert(expected.find("    color_map: ramp\n") + 20, "    opacity: 0.5\n");
  EXPECT_EQ(out, expected);
  auto s = resolve(out);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->layers[0].opacity, 0.5);
}

TEST(StyleEdit, AddsAMissingKeyToAFlowMapping) {
  const std::string out = edited(kStyle, set({"layers", size_t{2}, "enabled"}, boolean(false)));
  EXPECT_NE(out.find("  - { enabled: false, name: rim, behavior: silhouette, opacity: 0.5 }\n"), std::string::npos);
  EXPECT_FALSE(resolve(out)->layers[2].enabled);
}

TEST(StyleEdit, MovesWholeItemsWithTheirComments) {
  const std::string out = edited(kStyle, move_layer(2, 0));
  // The rim's line goes first; the base's comment, the shine's comments and the blank line stay
  // with their items; nothing else changes.
  const size_t base = kStyle.find("  # the base"), rim = kStyle.find("  - { name: rim"), tail = kStyle.find("quality:");
  EXPECT_EQ(out, kStyle.substr(0, base) + kStyle.substr(rim, tail - rim) + kStyle.substr(base, rim - base) + kStyle.substr(tail));
  auto s = resolve(out);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->layers[0].name, "rim");
  EXPECT_EQ(s->layers[2].name, "shine");
  const std::string swapped = edited(kStyle, move_layer(0, 1));
  EXPECT_LT(swapped.find("- name: shine"), swapped.find("# the base"));
  EXPECT_LT(swapped.find("# the base"), swapped.find("- name: base"));
}

TEST(StyleEdit, KeepsWindowsLineEndings) {
  std::string crlf;
  for (char c : kStyle) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string out = edited(crlf, set({"layers", size_t{0}, "blend"}, word("multiply")));
  EXPECT_NE(out.find("    color_map: ramp\r\n    blend: multiply\r\n"), std::string::npos);
  EXPECT_EQ(out.find("multiply\n"), std::string::npos);
}

TEST(StyleEdit, RefusesWhatItCannotRewriteForSure) {
  EXPECT_EQ(refused(kStyle, set({"maps", "nope", "stops"}, number(1))), "maps.nope is not in the file");
  EXPECT_EQ(refused(kStyle, set({"layers", size_t{9}, "opacity"}, number(1))), "layers[9] is not in the file");
  EXPECT_EQ(refused(kStyle, set({"layers", size_t{0}, "opacity"}, number(std::nan("")))), "a number must be finite");
  EXPECT_EQ(refused(kStyle, set({"maps", "ramp", "stops", size_t{0}, size_t{1}}, color("#12345"))),
            "a colour is \"#rrggbb\" or \"#rrggbbaa\"");
  // No caller text reaches the file: a word is letters, digits and '_'.
  EXPECT_NE(refused(kStyle, set({"layers", size_t{0}, "blend"}, word("add\nstylc: 2"))).find("a word is"), std::string::npos);
  EXPECT_NE(refused(kStyle, set({"layers", size_t{0}, "x: 1\ny"}, word("add"))).find("not a key"), std::string::npos);
  // A block value, and a list written in flow style, are left to the text editor.
  EXPECT_NE(refused("stylc: 1\nlayers:\n  - behavior: |\n      diffuse(key)\n", set({"layers", size_t{0}, "behavior"}, word("x")))
                .find("several lines or as a block"),
            std::string::npos);
  EXPECT_NE(refused("stylc: 1\nlayers: [{ behavior: diffuse(key) }, { behavior: silhouette }]\n", move_layer(0, 1))
                .find("block list"),
            std::string::npos);
  EXPECT_EQ(refused(kStyle, move_layer(0, 5)), "layers has no item 5");
  EXPECT_NE(refused("stylc: 1\nlayers: [\n", set({"stylc"}, number(1))).find("does not parse"), std::string::npos);
  EXPECT_EQ(refused("stylc: 1\nstylc: 1\n", set({"stylc"}, number(2))), "stylc is written twice");
}

TEST(StyleEdit, OutlineReadsLayersAndStopsAsWritten) {
  std::string error;
  const auto o = outline_style(kStyle, error);
  ASSERT_TRUE(o) << error;
  ASSERT_EQ(o->layers.size(), 3u);
  EXPECT_EQ(o->layers[0].name, "base");
  EXPECT_EQ(o->layers[0].blend, "normal");
  EXPECT_EQ(o->layers[0].opacity, 1.0);
  EXPECT_EQ(o->layers[0].color_map, "ramp");
  EXPECT_EQ(o->layers[1].blend, "add");
  EXPECT_EQ(o->layers[1].value_map, "gloss");
  EXPECT_EQ(o->layers[2].opacity, 0.5);
  ASSERT_EQ(o->maps.size(), 2u);
  EXPECT_EQ(o->maps[0].name, "ramp");
  EXPECT_EQ(o->maps[0].interpolation, "constant");
  ASSERT_EQ(o->maps[0].stops.size(), 3u);
  EXPECT_TRUE(o->maps[0].stops[1].color);
  EXPECT_EQ(o->maps[0].stops[1].position, 0.5);
  EXPECT_EQ(o->maps[0].stops[1].value[1], 0.9);
  EXPECT_EQ(o->maps[0].stops[1].value[3], 1.0);
  EXPECT_DOUBLE_EQ(*o->maps[0].stops[0].value[2], 0x30 / 255.0);
  EXPECT_FALSE(o->maps[1].stops[1].color);
  EXPECT_EQ(o->maps[1].stops[1].value[0], 1.0);
  EXPECT_FALSE(outline_style("a: [", error));
}

// Every edit the page makes, on every example style as its author wrote it: the result resolves,
// holds the new value and the same layers otherwise (or the edit is refused with a reason).
TEST(StyleEdit, EveryPageEditOnEveryExampleStyle) {
  namespace fs = std::filesystem;
  size_t styles = 0, made = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(STYLC_SOURCE_DIR) / "styles")) {
    if (entry.path().extension() != ".yaml") continue;
    ++styles;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string original = text.str();
    const std::string name = entry.path().filename().string();
    const auto before = resolve(original);
    ASSERT_TRUE(before) << name;
    std::string error;
    const auto outline = outline_style(original, error);
    ASSERT_TRUE(outline) << name << ": " << error;
    auto check = [&](const StyleEdit& e, auto holds) {
      const auto out = apply_style_edit(original, e, error);
      if (!out) {
        EXPECT_FALSE(error.empty()) << name;
        return;
      }
      ++made;
      const auto after = resolve(*out);
      ASSERT_TRUE(after) << name << ", " << edit_path_text(e.path) << ":\n" << *out;
      ASSERT_EQ(after->layers.size(), before->layers.size()) << name;
      holds(*after);
    };
    for (size_t i = 0; i < before->layers.size(); ++i) {
      check(set({"layers", i, "opacity"}, number(0.25)), [&](const Style& s) { EXPECT_EQ(s.layers[i].opacity, 0.25) << name; });
      check(set({"layers", i, "blend"}, word("screen")), [&](const Style& s) { EXPECT_EQ(s.layers[i].blend, BlendMode::Screen) << name; });
      check(set({"layers", i, "enabled"}, boolean(!before->layers[i].enabled)),
            [&](const Style& s) { EXPECT_NE(s.layers[i].enabled, before->layers[i].enabled) << name; });
      if (i + 1 < before->layers.size())
        check(move_layer(i, i + 1), [&](const Style& s) {
          EXPECT_EQ(s.layers[i].name, before->layers[i + 1].name) << name;
          EXPECT_EQ(s.layers[i + 1].name, before->layers[i].name) << name;
        });
    }
    for (const OutlineMap& m : outline->maps)
      for (size_t k = 0; k < m.stops.size(); ++k) {
        const size_t index = static_cast<size_t>(&m - outline->maps.data());
        const double lo = k > 0 ? *m.stops[k - 1].position : 0, hi = k + 1 < m.stops.size() ? *m.stops[k + 1].position : 1;
        const double mid = std::round((lo + hi) * 500) / 1000;  // between its neighbours, as a drag leaves it
        check(set({"maps", m.name, "stops", k, size_t{0}}, number(std::clamp(mid, lo, hi))),
              [&](const Style& s) { EXPECT_NEAR(s.maps[index].stops[k].position, std::clamp(mid, lo, hi), 1e-12) << name; });
        if (m.stops[k].color)
          check(set({"maps", m.name, "stops", k, size_t{1}}, color("#336699")),
                [&](const Style& s) { EXPECT_NEAR(s.maps[index].stops[k].value[2], 0x99 / 255.0, 1e-12) << name; });
      }
  }
  EXPECT_GE(styles, 15u);
  EXPECT_GT(made, 200u);
}

}  // namespace
}  // namespace stylc
