#pragma once
// Line integral convolution as a screen pass kind (passes/screen_pass_kind.h): the field passes
// and the LIC passes of stylc/pass_layout.h.
#include "passes/screen_pass_kind.h"

namespace stylc {

ScreenPassKind lic_pass_kind();

}  // namespace stylc
