#pragma once
// The OpenGL context the offscreen renderer draws with. One platform is
// compiled in (GRAB_TAMP_GL_PLATFORM): Mesa's EGL surfaceless (the default)
// or OSMesa (the fallback where EGL is unavailable).
#include <memory>

namespace grab_tamp::sim {

class GlContext {
 public:
  virtual ~GlContext() = default;
};

// Makes a context current on this thread; throws SimError when it cannot.
std::unique_ptr<GlContext> makeGlContext(int width, int height);

}  // namespace grab_tamp::sim
