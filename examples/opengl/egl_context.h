#pragma once
// An OpenGL 3.3 core context with no window and no display server: EGL's surfaceless platform
// (EGL_MESA_platform_surfaceless), as on a headless build machine with Mesa's llvmpipe. The
// client renders into its own framebuffer objects.
#include <epoxy/egl.h>

namespace stylgl {

class EglContext {
 public:
  EglContext();  // throws std::runtime_error saying which EGL step failed
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace stylgl
