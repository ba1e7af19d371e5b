#pragma once
// Robots drawn as one quad each, shaded by a GLSL fragment shader that computes the
// chassis disk, its outline, the wheels, the heading mark and the handle dot from the
// pixel's position in the robot's frame. Four vertices per robot instead of a few hundred
// for tessellated disks: llvmpipe's per-vertex and per-triangle cost is what limits a
// 1,000-robot frame, not its fill rate. The shapes are exact (a true circle), with hard
// edges; supersampling anti-aliases them like every other layer.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "render/palette.hpp"
#include "render/triangle_batch.hpp"

namespace formsim::render {

/// One robot in framebuffer pixels (x right, y down).
struct RobotSprite {
  PixelPoint center;          ///< axle centre [px]
  float radius = 1;           ///< chassis radius [px], > 0
  float theta = 0;            ///< heading [rad], world convention (CCW from +x, y up)
  PixelPoint handle;          ///< handle point [px]
  palette::Rgba8 fill{};      ///< chassis
  palette::Rgba8 outline{};   ///< chassis rim
  palette::Rgba8 mark{};      ///< heading wedge and the ring around the handle dot
  float outline_width = 1;    ///< rim width [px], inward from the radius
  float wheel_half_width = 1; ///< half the wheel's width across the heading [px]
  float handle_radius = 1;    ///< white handle dot [px]
  float handle_ring = 1;      ///< dark ring around the handle dot [px]
};

/// Geometry of the robot glyph in units of the chassis radius (the shader and the
/// pixel tests share these numbers).
namespace robot_glyph {
inline constexpr float kWheelHalfLength = 0.28f;  ///< along the heading, wheels centred on the axle at ±1
inline constexpr float kWedgeStart = 0.4f;         ///< heading wedge base (keeps the centre in the fill colour)
inline constexpr float kWedgeTip = 0.95f;          ///< heading wedge tip
inline constexpr float kWedgeHalfWidth = 0.3f;     ///< half the wedge's base
}  // namespace robot_glyph

/// Collects robots, then draws them with one glDrawElements call. Needs a current GL
/// (2.1+ with GLSL 1.30) context at construction and when drawing; one per context.
class RobotSprites {
 public:
  /// Compiles the shader program; throws std::runtime_error with the GL log on failure.
  RobotSprites();
  ~RobotSprites();
  RobotSprites(const RobotSprites&) = delete;
  RobotSprites& operator=(const RobotSprites&) = delete;

  void clear();
  void add(const RobotSprite& r);
  std::size_t size() const { return vertices_.size() / 4; }
  /// Grows [x0, x1] × [y0, y1] to hold every quad's corners [px].
  void extendBounds(float& x0, float& y0, float& x1, float& y1) const {
    for (const Vertex& v : vertices_) {
      x0 = std::min(x0, v.x);
      y0 = std::min(y0, v.y);
      x1 = std::max(x1, v.x);
      y1 = std::max(y1, v.y);
    }
  }

  /// Draws the robots in the order added, with the current modelview-projection matrix
  /// and blending state; leaves the fixed-function pipeline active afterwards.
  void draw(palette::Rgba8 wheel, palette::Rgba8 handle_dot);

 private:
  struct Vertex {
    float x, y;          // framebuffer position [px]
    float u, v;          // robot frame: forward, left [radii]
    float hu, hv;        // handle position in the robot frame [radii]
    float hr, hring;     // handle dot radius and ring width [radii]
    float ow, ww;        // outline width, wheel half width [radii]
    std::uint8_t fill[4], outline[4], mark[4];
  };
  std::vector<Vertex> vertices_;
  std::vector<std::uint32_t> indices_;
  unsigned program_ = 0;
  int u_wheel_ = -1, u_dot_ = -1;
};

}  // namespace formsim::render
