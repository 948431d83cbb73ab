#pragma once
// The page's edits of STYLE.yaml (docs/live.md): the outline it edits, and each edit written into
// the file by stylc's text edits (stylc/style_edit.h), atomically, only if the file is still the
// text the page read. The page names that text by a hash of its bytes (its `base`); any other
// write since (an editor's save) makes the edit a conflict, refused, never merged.
#include <string>

#include <nlohmann/json.hpp>

namespace stylrun::live {

struct EditAnswer {
  int status = 200;   // 200 written; 400 an edit that cannot be made; 409 the file changed
  nlohmann::json body;  // {base} when written, else {error}
};

// GET /source: {base, layers, maps}, or {error} (with 409) when the file cannot be read or parsed.
EditAnswer style_source(const std::string& style_path);

// POST /edit with {base, op: "set", path, value: {number|color|word|boolean}} or
// {base, op: "move", path, from, to}.
EditAnswer edit_style_file(const std::string& style_path, const std::string& request_body);

// Replaces the whole file by `text` (a style stylfit wrote for the page's strokes) if it still
// holds the text `base` names; its old text is kept beside it as STYLE.yaml~, or STYLE.yaml.~N~
// when that exists (named in the answer's `backup`). Both files are written, or neither.
EditAnswer replace_style_file(const std::string& style_path, const std::string& base, const std::string& text);

// The 409 a change made on `base` gets when the file no longer holds that text (a fit checks
// before it runs stylfit), or 200.
EditAnswer check_base(const std::string& style_path, const std::string& base);

}  // namespace stylrun::live
