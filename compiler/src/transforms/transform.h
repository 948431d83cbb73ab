#pragma once
// Stage 4, transforms: IR to IR, each a pure function in its own file with its own test.
// All of them keep the IR's invariants (ir.h) and never change what a pixel shows, except
// remove_identity_maps, which removes a lookup's quantization (the result gets more exact).
#include <optional>
#include <vector>

#include "bake/map_baker.h"
#include "stylc/ir.h"

namespace stylc {

class Diagnostics;

// Baked maps on demand, quantized as the atlas will hold them, so folding map(constant) gives
// exactly what the shader would have read.
class MapTable {
 public:
  // Bakes the maps of `module`. Transforms keep the module's map list and only ever append to
  // it: a transform that creates a map adds its definition here too (add()), at the index it
  // gets in the new module.
  MapTable(const ir::Module& module, Diagnostics& diags);
  int add(Map definition);
  // nullptr when baking failed (the error is reported once).
  const BakedMap* baked(int map);
  // The map's texels after atlas quantization.
  const std::vector<Color>* quantized(int map);

 private:
  std::vector<Map> maps_;
  Quality quality_;
  Diagnostics& diags_;
  std::vector<std::optional<BakedMap>> baked_;
  std::vector<std::optional<std::vector<Color>>> quantized_;
  std::vector<bool> tried_;
};

struct TransformContext {
  MapTable& maps;
};

ir::Module fold_constants(const ir::Module& m, TransformContext& ctx);
ir::Module remove_identity_maps(const ir::Module& m, TransformContext& ctx);
ir::Module eliminate_common_subexpressions(const ir::Module& m);
ir::Module eliminate_dead_code(const ir::Module& m, TransformContext& ctx);

// fold, identity maps, fold again, CSE, DCE.
ir::Module optimize(const ir::Module& m, TransformContext& ctx);

}  // namespace stylc
