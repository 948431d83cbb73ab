#include "style_file_edits.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

#include "stylc/compiler.h"
#include "stylc/style_edit.h"
#include "style_file_replace.h"

namespace stylrun::live {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

EditAnswer fail(int status, std::string message) { return {status, json{{"error", std::move(message)}}}; }

// The file's bytes, at most the compiler's limit for a style file.
std::optional<std::string> read_style(const std::string& path, std::string& error) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size > stylc::kMaxStyleBytes) {
    error = ec ? path + ": cannot be read" : path + ": larger than a style file may be";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    error = path + ": cannot be read";
    return std::nullopt;
  }
  return text.str();
}

// FNV-1a, 64 bits, as 16 hex digits: names one text of the file (not a secret, not a defence).
std::string text_hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string conflict_message(const std::string& style_path) {
  return fs::path(style_path).filename().string() + " changed since the page read it (saved in an editor?): the edit was not written";
}

json maybe(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// The request's edit, or why it is not one.
std::optional<stylc::StyleEdit> parse_edit(const json& j, std::string& error) {
  stylc::StyleEdit e;
  const auto op = j.find("op");
  const auto path = j.find("path");
  if (op == j.end() || !op->is_string() || (*op != "set" && *op != "move")) {
    error = "op: \"set\" or \"move\"";
    return std::nullopt;
  }
  if (path == j.end() || !path->is_array() || path->empty() || path->size() > 16) {
    error = "path: a list of 1 to 16 keys and indexes";
    return std::nullopt;
  }
  for (const json& step : *path) {
    if (step.is_string()) e.path.emplace_back(step.get<std::string>());
    else if (step.is_number_unsigned()) e.path.emplace_back(step.get<size_t>());
    else {
      error = "path: each step is a key (a string) or an index (a number >= 0)";
      return std::nullopt;
    }
  }
  if (*op == "move") {
    e.op = stylc::StyleEdit::Op::Move;
    const auto from = j.find("from"), to = j.find("to");
    if (from == j.end() || to == j.end() || !from->is_number_unsigned() || !to->is_number_unsigned()) {
      error = "from, to: indexes (numbers >= 0)";
      return std::nullopt;
    }
    e.from = from->get<size_t>();
    e.to = to->get<size_t>();
    return e;
  }
  const auto value = j.find("value");
  if (value == j.end() || !value->is_object() || value->size() != 1) {
    error = "value: an object with one of number, color, word, boolean";
    return std::nullopt;
  }
  const std::string kind = value->begin().key();
  const json& v = value->begin().value();
  using Kind = stylc::EditValue::Kind;
  if (kind == "number" && v.is_number()) e.value = {Kind::Number, v.get<double>(), "", false};
  else if (kind == "color" && v.is_string()) e.value = {Kind::Color, 0, v.get<std::string>(), false};
  else if (kind == "word" && v.is_string()) e.value = {Kind::Word, 0, v.get<std::string>(), false};
  else if (kind == "boolean" && v.is_boolean()) e.value = {Kind::Boolean, 0, "", v.get<bool>()};
  else {
    error = "value: an object with one of number (a number), color, word (strings), boolean";
    return std::nullopt;
  }
  return e;
}

}  // namespace

EditAnswer style_source(const std::string& style_path) {
  std::string error;
  const auto text = read_style(style_path, error);
  if (!text) return fail(409, error);
  const auto outline = stylc::outline_style(*text, error);
  if (!outline) return fail(409, fs::path(style_path).filename().string() + " does not parse: " + error);
  json layers = json::array(), maps = json::array();
  for (const stylc::OutlineLayer& l : outline->layers)
    layers.push_back({{"name", l.name},
                      {"blend", l.blend},
                      {"opacity", maybe(l.opacity)},
                      {"enabled", l.enabled ? json(*l.enabled) : json(nullptr)},
                      {"color_map", l.color_map},
                      {"value_map", l.value_map}});
  for (const stylc::OutlineMap& m : outline->maps) {
    json stops = json::array();
    for (const stylc::OutlineStop& s : m.stops)
      stops.push_back({{"position", maybe(s.position)},
                       {"color", s.color},
                       {"value", {maybe(s.value[0]), maybe(s.value[1]), maybe(s.value[2]), maybe(s.value[3])}}});
    maps.push_back({{"name", m.name}, {"interpolation", m.interpolation}, {"image", m.from_image}, {"stops", stops}});
  }
  return {200, json{{"base", text_hash(*text)}, {"layers", layers}, {"maps", maps}}};
}

namespace {

// The write both kinds of change share: `change` makes the new text from the current one (or
// fails with an answer), and it replaces the file only if the file still holds the text `base`
// names (style_file_replace.h); `backup` also keeps the old text beside it. One write at a time:
// each starts from the file the previous one wrote.
template <class Change>
EditAnswer write_if_unchanged(const std::string& style_path, const std::string& base, bool backup, Change change) {
  std::lock_guard<std::mutex> lock(style_write_mutex());
  std::string error;
  const auto text = read_style(style_path, error);
  if (!text) return fail(409, error);
  if (text_hash(*text) != base) return fail(409, conflict_message(style_path));
  std::optional<std::string> changed;
  if (EditAnswer refused = change(*text, changed); !changed) return refused;
  // A link is followed: the file it names is replaced, the link stays.
  std::error_code ec;
  const fs::path target = fs::is_symlink(style_path, ec) ? fs::canonical(style_path, ec) : fs::path(style_path);
  const Replaced r = replace_if_unchanged(target.string(), *text, *changed, backup);
  if (r.status != 200) return fail(r.status, r.error);
  json answer{{"base", text_hash(*changed)}};
  if (backup) answer["backup"] = r.backup;
  return {200, answer};
}

}  // namespace

EditAnswer edit_style_file(const std::string& style_path, const std::string& request_body) {
  const json request = json::parse(request_body, nullptr, false);
  if (request.is_discarded() || !request.is_object()) return fail(400, "an edit is a JSON object");
  const auto base = request.find("base");
  if (base == request.end() || !base->is_string()) return fail(400, "base: the hash /source gave for the text edited");
  std::string error;
  const auto edit = parse_edit(request, error);
  if (!edit) return fail(400, error);
  return write_if_unchanged(style_path, base->get<std::string>(), false, [&](const std::string& text, std::optional<std::string>& out) {
    out = stylc::apply_style_edit(text, *edit, error);
    return fail(400, fs::path(style_path).filename().string() + ": " + error);
  });
}

EditAnswer check_base(const std::string& style_path, const std::string& base) {
  std::string error;
  const auto text = read_style(style_path, error);
  if (!text) return fail(409, error);
  if (text_hash(*text) != base) return fail(409, conflict_message(style_path));
  return {200, json::object()};
}

EditAnswer replace_style_file(const std::string& style_path, const std::string& base, const std::string& text) {
  return write_if_unchanged(style_path, base, true, [&](const std::string&, std::optional<std::string>& out) {
    out = text;
    return EditAnswer{};
  });
}

}  // namespace stylrun::live
