// The OSMesa GL module (libformsim-gl-osmesa.so): the renderer in an OSMesa context, Mesa's
// software rasterizer (llvmpipe) without any display. The default back end.
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <stdexcept>

#include "render/gl_renderer.hpp"

namespace formsim::render {
namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    // No depth, stencil or accumulation buffers: layers are composited in draw order.
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (ctx_ == nullptr) throw std::runtime_error("OpenGL (osmesa): could not create a context");
  }
  ~OsmesaContext() override {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // OSMesa needs a colour buffer to make a context current, and copies it out after every
  // frame: a 16 × 16 dummy, since the renderer draws into framebuffer objects.
  bool makeCurrent() override { return OSMesaMakeCurrent(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, 16, 16) != 0; }
  const char* name() const override { return "osmesa"; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::array<std::uint8_t, 16 * 16 * 4> dummy_{};
};

}  // namespace
}  // namespace formsim::render

extern "C" __attribute__((visibility("default"))) const formsim::render::GlModuleEntry* FORMSIM_GL_MODULE_ENTRY() {
  return formsim::render::glModuleEntry<formsim::render::OsmesaContext>("osmesa");
}
