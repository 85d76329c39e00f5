#include <GL/osmesa.h>

#include <vector>

#include "gl_context.h"
#include "grab_tamp/sim/mujoco_model.h"

namespace grab_tamp::sim {
namespace {

// OSMesa renders into a client buffer; MuJoCo draws into its own offscreen
// framebuffer object, so the buffer only has to exist.
class OsMesaContext : public GlContext {
 public:
  OsMesaContext(int width, int height) : buffer_(static_cast<size_t>(width) * height * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!context_) throw SimError("OSMesa: cannot create a context");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
      throw SimError("OSMesa: cannot make the context current");
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> makeGlContext(int width, int height) { return std::make_unique<OsMesaContext>(width, height); }

}  // namespace grab_tamp::sim
