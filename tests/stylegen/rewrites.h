#pragma once
// Metamorphic rewrites of a generated style: edits that must not change the rendered image.
//  - commute: reorder the arguments of a multiply or screen (both are commutative products);
//  - identity map: map(e, I) or value_map: I with I linear through (0, 0), (1, 1) (and maybe
//    more points on y = x): exactly what the compiler's is_identity_map() removes, so the lookup
//    and its quantization disappear;
//  - double inversion: e -> invert(invert(e)), since 1 - (1 - e) = e;
//  - opacity split: a normal-blend layer of opacity o whose colour is opaque (grey, or a colour
//    map that is alpha 1 everywhere) becomes two copies with opacities o1, o2 where
//    (1 - o1)(1 - o2) = 1 - o. With the W3C source-over of docs/style-format.md and B = Cs
//    (normal), a layer of alpha a maps the premultiplied backdrop P to a·Cs + (1 - a)·P and
//    its alpha A to a + (1 - a)·A, so two layers of one colour compose to alpha
//    1 - (1 - a1)(1 - a2), exactly. It is not exact for other modes (B depends on Cb, which
//    the first copy changed) nor for translucent colours (a = alpha·opacity does not split).
#include <cstdint>
#include <string>
#include <vector>

#include "style_model.h"

namespace stylegen {

struct RewrittenStyle {
  StyleModel style;
  std::vector<std::string> applied;  // what was done, for failure messages
};

// One to three applicable rewrites chosen from `seed`; `applied` is empty when none applied.
RewrittenStyle rewrite(const StyleModel& style, uint64_t seed);

}  // namespace stylegen
