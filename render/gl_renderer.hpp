#pragma once
// The renderer proper (gl_renderer.cpp): draws a Scene with OpenGL in a context given by a
// back end. Built into the GL modules only (frame_renderer.hpp); internal to render/.

#include <memory>

#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"

namespace formsim::render {

class GlRenderer final : public FrameRenderer {
 public:
  /// options must be valid (validate). Throws std::runtime_error if the context cannot be
  /// made current, the framebuffer or the shaders cannot be made, or the font is missing.
  GlRenderer(const RenderOptions& options, std::unique_ptr<GlContext> context);
  ~GlRenderer() override;
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  const Image& render(const Scene& scene, const CameraView& view) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The entry object of a module whose back end makes contexts with make_context (which
/// throws std::runtime_error when it cannot).
template <class Context>
const GlModuleEntry* glModuleEntry(const char* backend) {
  static const GlModuleEntry entry{kGlModuleAbi, sizeof(RenderOptions), sizeof(Scene), sizeof(Image), backend,
                                   [](const RenderOptions& o) -> FrameRenderer* {
                                     return new GlRenderer(o, std::make_unique<Context>());
                                   }};
  return &entry;
}

}  // namespace formsim::render
