#pragma once
// Stage 7, manifest: the JSON contract an engine integrates against (docs/manifest.md).
#include <string>

#include "backend/target.h"
#include "stylc/artifacts.h"
#include "passes/varyings.h"
#include "stylc/shading_mode.h"
#include "stylc/ir.h"
#include "stylc/maps.h"
#include "stylc/requirements.h"
#include "stylc/resources.h"

namespace stylc {

struct ManifestInput {
  const ir::Module& module;
  const Backend& target;             // its name is the passes' "language"; it places the bindings
  const Requirements& requirements;  // of the whole style (every pass)
  const ResourcePlan& resources;     // the style pass's (its uniform block is every pass's)
  const Atlas* atlas;
  std::string source;           // the style file as given
  std::string source_file;      // the style file relative to the manifest's folder
  std::string atlas_file;
  const std::vector<PassArtifact>& passes;  // in execution order, the style pass last, compiled
  // The command line's quality overrides as KEY=VALUE, in order: with the source, what it takes
  // to compile the same passes again (a runtime validating against the reference does).
  std::vector<std::string> quality_settings;
  std::string profile;  // the target's compile profile ("ps_6_0"), or ""
  ShadingMode mode = ShadingMode::Deferred;
};

std::string write_manifest(const ManifestInput& in);

}  // namespace stylc
