#pragma once
// Off-screen frames of a Scene with software OpenGL (Mesa's llvmpipe; no display needed),
// through OSMesa or EGL. The GL code and libraries live in a module (gl_module.hpp) that is
// loaded when the first Renderer is made: a program that never renders never loads GL.

#include <array>
#include <memory>
#include <optional>
#include <string_view>

#include "render/image.hpp"
#include "render/scene.hpp"

namespace formsim::render {

/// How the OpenGL context is made. Both draw with llvmpipe; their frames agree within the
/// tolerance stated in docs/performance.md (tests/render/check_gl_backends.cmake).
enum class GlBackend {
  OSMesa,  ///< OSMesa (Debian's libosmesa6); the default
  Egl,     ///< EGL on Mesa's software device, no surface (libegl1, libegl-mesa0, libgl1-mesa-dri)
};

/// "osmesa" or "egl".
const char* glBackendName(GlBackend b);
/// The back end named name ("osmesa" or "egl"), or nothing.
std::optional<GlBackend> parseGlBackend(std::string_view name);

struct RenderOptions {
  int width = 1280;  ///< output width [pixels], even (H.264/yuv420p needs it), 16..8192
  int height = 720;  ///< output height [pixels], even, 16..8192
  /// Anti-aliasing: the frame is drawn at supersample× the size and box-filtered down.
  /// 1..4 (1 = no anti-aliasing; 2 is a good default; width·supersample and
  /// height·supersample must not exceed OSMesa's 16384).
  int supersample = 2;
  bool show_rays = false;      ///< draw Scene::rays (sensed points are drawn whenever given)
  bool show_scale_bar = true;  ///< a labelled scale bar of a round number of metres, bottom-left
  GlBackend gl = GlBackend::OSMesa;  ///< how the GL context is made
};

/// Throws std::invalid_argument naming the first bad field of `o` (see RenderOptions).
void validate(const RenderOptions& o);

class FrameRenderer;  // frame_renderer.hpp

/// Draws scenes into an RGBA Image. Owns a GL context (of options.gl) and a FreeType face:
/// use one Renderer per thread (one at a time may use it; it makes its context current on
/// each call). The construction throws std::invalid_argument on bad options,
/// GlModuleError if the back end's module cannot be loaded (gl_module.hpp), and
/// std::runtime_error if the GL context or the font (see locateFont) cannot be set up.
///
/// Layers, bottom to top: background colour and metre grid (see paintBackground), leader
/// path, obstacles (fill, outline), walls, trails, sensor rays, sensed points, formation
/// places, neighbour links, collision halos, robots (chassis fill and rim, wheels, heading
/// wedge, handle dot; see robot_sprites.hpp), collision marks, leader marker, the title
/// panel and the scale bar, then the text. Nothing from the scene is drawn over a robot
/// except collision marks and the leader, so the pixel at a robot's centre is
/// palette::robot(group) exactly when no other robot, mark or leader covers it and the
/// handle dot does not (handle dot radius is 0.1 × radius plus a thin ring; the heading
/// wedge starts at 0.4 × radius).
///
/// How: the layers are drawn at supersample× size onto transparent black (premultiplied
/// alpha), box-filtered down and composited over the CPU-painted background
/// (resolveOver); robots are one shader-drawn quad each; everything else is one indexed
/// triangle batch below the robots and one above. The static layers (leader path,
/// obstacles, walls) are drawn and composited over the grid only when they or the view
/// change, and the result is the background of the following frames: with a fixed camera
/// a frame draws only what moves. Only the bounding box of what is drawn is cleared, read
/// back and filtered (an off-screen framebuffer of about that size); the title panel and
/// the scale bar are blended on the CPU at output resolution, like the text. The output is
/// a function of (scene, view) alone, whatever was rendered before.
class Renderer {
 public:
  explicit Renderer(const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const RenderOptions& options() const;

  /// Draws one frame. view.meters_per_pixel must be finite and > 0 (else
  /// std::invalid_argument). The returned Image is options().width × height, fully
  /// opaque, and stays valid (and unchanged) until the next call of render.
  const Image& render(const Scene& scene, const CameraView& view);

  /// Output pixel (col, row) containing the world point p, row 0 at the top; may lie
  /// outside the picture. The view's centre maps to (width/2, height/2).
  std::array<int, 2> worldToPixel(const CameraView& view, Point p) const;

 private:
  RenderOptions options_;
  std::unique_ptr<FrameRenderer> impl_;  // made by the GL module
};

}  // namespace formsim::render
