#pragma once
#include "options.h"

namespace stylrun::cli {

// stylrun --scene (docs/scenes.md): exit status 0, or 1 when --validate finds a style apart.
// Throws on errors (stylrun::Error, Failure).
int run_scene(const Options& o);

}  // namespace stylrun::cli
