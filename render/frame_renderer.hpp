#pragma once
// The seam between the formsim program and a GL module (gl_module.hpp): the abstract
// renderer a module makes, and the one C symbol it exports. Internal to render/ (not
// installed); the module and the program are built from the same sources, and the module
// checks that with abi and the sizes below before its renderer is used.

#include <cstddef>
#include <cstdint>

#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace formsim::render {

/// What Renderer forwards to: draws scenes into an image (see Renderer for the contract).
/// One per thread at a time, as Renderer.
class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  /// view is checked by the caller (finite centre, meters_per_pixel > 0).
  virtual const Image& render(const Scene& scene, const CameraView& view) = 0;
};

/// Bumped whenever FrameRenderer, GlModuleEntry or the types they pass change.
inline constexpr std::uint32_t kGlModuleAbi = 1;

/// What a module's entry point returns (a static object, valid while the module is loaded).
struct GlModuleEntry {
  std::uint32_t abi;             ///< kGlModuleAbi of the module's build
  std::size_t options_size;      ///< sizeof(RenderOptions) there
  std::size_t scene_size;        ///< sizeof(Scene) there
  std::size_t image_size;        ///< sizeof(Image) there
  const char* backend;           ///< "osmesa" or "egl"
  /// A renderer for validated options (Renderer calls validate first); the caller owns it.
  /// Throws std::runtime_error if the GL context or the font cannot be set up.
  FrameRenderer* (*create)(const RenderOptions& options);
};

}  // namespace formsim::render

/// The one symbol a GL module exports, looked up by name with dlsym.
#define FORMSIM_GL_MODULE_ENTRY formsim_gl_module_entry_v1
#define FORMSIM_GL_MODULE_ENTRY_NAME "formsim_gl_module_entry_v1"
extern "C" const formsim::render::GlModuleEntry* FORMSIM_GL_MODULE_ENTRY();
