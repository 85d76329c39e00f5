#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "gl_context.h"
#include "grab_tamp/sim/mujoco_model.h"

namespace grab_tamp::sim {
namespace {

class EglContext : public GlContext {
 public:
  EglContext() {
    const auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) throw SimError("EGL: eglGetPlatformDisplayEXT is not available (install libegl-mesa0)");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw SimError("EGL: cannot initialize the surfaceless Mesa display (error " + std::to_string(eglGetError()) + ")");
    const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_RED_SIZE,      8,              EGL_GREEN_SIZE,      8,
                                 EGL_BLUE_SIZE,     8,              EGL_ALPHA_SIZE,      8,
                                 EGL_DEPTH_SIZE,    24,             EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display_, attributes, &config, 1, &count) || count < 1)
      throw SimError("EGL: no RGBA8 + depth24 configuration for OpenGL");
    eglBindAPI(EGL_OPENGL_API);
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT || !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw SimError("EGL: cannot create or bind an OpenGL context (error " + std::to_string(eglGetError()) + ")");
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> makeGlContext(int, int) { return std::make_unique<EglContext>(); }

}  // namespace grab_tamp::sim
