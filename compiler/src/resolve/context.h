#pragma once
// State shared by the resolver's per-section files.
#include <string>
#include <utility>
#include <vector>

#include "stylc/diagnostics.h"
#include "stylc/source.h"
#include "reader/syntax.h"
#include "stylc/style.h"

namespace stylc {

struct ResolveContext {
  const Source& source;
  Diagnostics& diags;
  std::string style_dir;  // images are relative to the style file's folder
  Style style;
  // Every image file the style names, with where, read or not and even when the style has errors
  // (the files a compile read: a --out-dir run's outputs may not replace them).
  std::vector<std::pair<std::string, Span>>* images = nullptr;
};

}  // namespace stylc
