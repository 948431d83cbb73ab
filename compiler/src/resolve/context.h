#pragma once
// State shared by the resolver's per-section files.
#include <string>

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
};

}  // namespace stylc
