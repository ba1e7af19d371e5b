// Renderer: checks its options and the camera, and forwards to the renderer that its back
// end's GL module makes (gl_module.hpp). The GL code is in gl_renderer.cpp.
#include "render/renderer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "render/frame_renderer.hpp"
#include "render/gl_module.hpp"

namespace formsim::render {

namespace {
constexpr int kMaxFramebuffer = 16384;  // OSMesa's OSMESA_MAX_WIDTH/HEIGHT in Mesa; llvmpipe's largest renderbuffer
}  // namespace

const char* glBackendName(GlBackend b) { return b == GlBackend::Egl ? "egl" : "osmesa"; }

std::optional<GlBackend> parseGlBackend(std::string_view name) {
  if (name == "osmesa") return GlBackend::OSMesa;
  if (name == "egl") return GlBackend::Egl;
  return std::nullopt;
}

void validate(const RenderOptions& o) {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("render options: " + what);
  };
  if (o.width < 16 || o.width > 8192 || o.width % 2 != 0)
    bad("width must be even and in [16, 8192] pixels (got " + std::to_string(o.width) + ")");
  if (o.height < 16 || o.height > 8192 || o.height % 2 != 0)
    bad("height must be even and in [16, 8192] pixels (got " + std::to_string(o.height) + ")");
  if (o.supersample < 1 || o.supersample > 4)
    bad("supersample must be in [1, 4] (got " + std::to_string(o.supersample) + ")");
  if (o.width * o.supersample > kMaxFramebuffer || o.height * o.supersample > kMaxFramebuffer)
    bad("width·supersample and height·supersample must be <= " +
        std::to_string(kMaxFramebuffer) + " (got " + std::to_string(o.width) + "x" +
        std::to_string(o.height) + " at " + std::to_string(o.supersample) + "x)");
  if (o.gl != GlBackend::OSMesa && o.gl != GlBackend::Egl) bad("unknown GL back end");
}

Renderer::Renderer(const RenderOptions& options) : options_(options) {
  validate(options);
  impl_.reset(loadGlModule(options.gl).create(options));
}

Renderer::~Renderer() = default;

const RenderOptions& Renderer::options() const { return options_; }

const Image& Renderer::render(const Scene& scene, const CameraView& view) {
  if (!(std::isfinite(view.meters_per_pixel) && view.meters_per_pixel > 0) || !std::isfinite(view.center.x) ||
      !std::isfinite(view.center.y)) {
    throw std::invalid_argument("rendering a frame: the camera needs a finite centre and meters_per_pixel > 0 (got " +
                                std::to_string(view.meters_per_pixel) + ")");
  }
  return impl_->render(scene, view);
}

std::array<int, 2> Renderer::worldToPixel(const CameraView& view, Point p) const {
  const double col = 0.5 * options_.width + (p.x - view.center.x) / view.meters_per_pixel;
  const double row = 0.5 * options_.height - (p.y - view.center.y) / view.meters_per_pixel;
  return {static_cast<int>(std::floor(col)), static_cast<int>(std::floor(row))};
}

}  // namespace formsim::render
