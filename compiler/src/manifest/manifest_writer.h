#pragma once
// Stage 7, manifest: the JSON contract an engine integrates against (docs/manifest.md).
#include <string>

#include "analysis/requirements.h"
#include "bake/atlas.h"
#include "emit/resources.h"

namespace stylc {

struct ManifestInput {
  const Style& style;
  const Requirements& requirements;
  const ResourcePlan& resources;
  const Atlas* atlas;
  std::string source;       // the style file as given
  std::string shader_file;  // file names relative to the manifest's folder
  std::string shader_language;  // "glsl" or "spirv"
  std::string atlas_file;
  size_t spirv_instructions = 0;
};

std::string write_manifest(const ManifestInput& in);

}  // namespace stylc
