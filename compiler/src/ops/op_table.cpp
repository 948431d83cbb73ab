// The operation table (stylc/ops.h). One row per operation, in enum order. It sits in a folder of
// its own, below every stage that reads it: the resolver, lowering, the IR, analysis, the writer.
// A new row also needs its entry in tests/ops/op_spellings.cpp; `ctest -R op_` then names every
// other place that does not know it yet (docs/compiler.md, "Adding an op").
#include "stylc/ops.h"

namespace stylc::ir {
namespace {

constexpr OpInfo kOps[] = {
    // op, name, min args, max args, ref, needs, param, snippet, commutative, parametrization, formula
    {Op::Const, "const", 0, 0, RefKind::None, kNeedNone, nullptr, nullptr, false, false, "c"},
    {Op::Diffuse, "diffuse", 0, 0, RefKind::Light, kNeedNormal, nullptr, "diffuse", false, true,
     "1 - acos(n . l) / pi"},
    {Op::Specular, "specular", 0, 0, RefKind::Light, kNeedNormal | kNeedViewVector | kNeedDepth, nullptr, "specular",
     false, true, "1 - acos(n . h) / pi, h = normalize(l + v)"},
    {Op::Silhouette, "silhouette", 0, 0, RefKind::None, kNeedNormal | kNeedViewVector | kNeedDepth, nullptr,
     "silhouette", false, true, "1 - 2 acos(max(n . v, 0)) / pi"},
    {Op::Curvature, "curvature", 0, 0, RefKind::None, kNeedNormal | kNeedNeighbours | kNeedDepth, "curvature_scale",
     "curvature", false, true, "0.5 (1 + tanh(curvature_scale * kappa)), kappa the screen-space mean curvature"},
    {Op::Thickness, "thickness", 0, 0, RefKind::None, kNeedDepth | kNeedBackDepth, "thickness_range", "thickness",
     false, true, "min(|depth - back_depth| / thickness_range, 1)"},
    {Op::Noise, "noise", 0, 0, RefKind::Noise, kNeedPosition, nullptr, nullptr, false, false,
     "d_N(model-space position)"},
    {Op::Multiply, "multiply", 1, -1, RefKind::None, kNeedNone, nullptr, nullptr, true, false, "a * b * ..."},
    {Op::Screen, "screen", 1, -1, RefKind::None, kNeedNone, nullptr, nullptr, true, false, "1 - (1 - a)(1 - b)..."},
    {Op::Invert, "invert", 1, 1, RefKind::None, kNeedNone, nullptr, "invert", false, false, "1 - a"},
    {Op::Map, "map", 1, 1, RefKind::Map, kNeedNone, nullptr, nullptr, false, false, "M(a), a value map"},
    {Op::Offset, "offset", 2, 2, RefKind::None, kNeedNone, nullptr, "offset", false, false,
     "clamp(a + scale (d - 0.5), 0, 1)"},
    {Op::Lic, "lic", 0, 1, RefKind::Noise, kNeedNone, nullptr, nullptr, false, false,
     "d_N smeared along the guide's screen gradient (or the tangents), in passes of its own"},
    {Op::Contour, "contour", 0, 0, RefKind::None, kNeedDistance, "contour_width", "contour", false, true,
     "min(D(p, c(p)) / contour_width, 1), D in pixels at 1080 lines to the nearest contour pixel"},
    {Op::Outside, "outside", 0, 0, RefKind::None, kNeedDistance, nullptr, "outside", false, true,
     "min(D(p, c(p)) / extend, 1) beyond the object, 0 on it"},
    {Op::Sculpt, "sculpt", 0, 0, RefKind::None, kNeedDistance, nullptr, "sculpt", false, true,
     "d_c / (d_c + d_m), the distances to the nearest contour and centre-line pixels"},
    {Op::Shadow, "shadow", 0, 0, RefKind::Light, kNeedNormal | kNeedPosition | kNeedShadow, nullptr, "shadow", false, true,
     "the fraction of the filter's shadow-map taps that light L reaches, 0 facing away from L"},
};

constexpr bool in_enum_order() {
  for (int i = 0; i < kOpCount; ++i)
    if (static_cast<int>(kOps[i].op) != i) return false;
  return true;
}
static_assert(sizeof kOps / sizeof kOps[0] == kOpCount, "one row per operation");
static_assert(in_enum_order(), "rows in enum order");

}  // namespace

const OpInfo& op_info(Op op) { return kOps[static_cast<int>(op)]; }
const char* op_name(Op op) { return op_info(op).name; }
bool is_commutative(Op op) { return op_info(op).commutative; }

std::optional<Op> find_op(std::string_view name) {
  for (const OpInfo& i : kOps)
    if (name == i.name) return i.op;
  return std::nullopt;
}

const OpInfo* op_table_begin() { return kOps; }
const OpInfo* op_table_end() { return kOps + kOpCount; }

}  // namespace stylc::ir
