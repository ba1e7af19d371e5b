// The OpenGL part of the renderer (see renderer.hpp for what it draws and how). It is
// compiled into each GL module (osmesa_module.cpp, egl_module.cpp), never into the formsim
// program: the GL libraries are loaded only when a frame is asked for (gl_module.hpp).
#include "render/gl_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1  // glBlendFuncSeparate (GL 1.4)
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "render/background.hpp"
#include "render/palette.hpp"
#include "render/resolve.hpp"
#include "render/robot_sprites.hpp"
#include "render/text.hpp"
#include "render/triangle_batch.hpp"
#include "render/triangulate.hpp"

namespace formsim::render {

namespace {

// The world → framebuffer map: output pixel coordinates (x right, y down, the view's
// centre at (W/2, H/2)) times the supersampling factor.
struct Transform {
  double cx, cy;    // view centre [m]
  double scale;     // framebuffer pixels per metre
  double half_w, half_h;  // framebuffer centre [px]

  PixelPoint operator()(const Point& p) const {
    return {static_cast<float>(half_w + (p.x - cx) * scale),
            static_cast<float>(half_h - (p.y - cy) * scale)};
  }
};

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Largest 1, 2 or 5 × 10^k not above x (x > 0).
double roundDown125(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / p;
  return (m >= 5.0 ? 5.0 : m >= 2.0 ? 2.0 : 1.0) * p;
}

std::string formatMetres(double m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

// Draws a batch with the fixed-function pipeline from client-side vertex arrays.
void drawBatch(const TriangleBatch& batch) {
  const auto& v = batch.vertices();
  if (v.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(BatchVertex), &v[0].x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(BatchVertex), &v[0].rgba[0]);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(batch.indices().size()), GL_UNSIGNED_INT,
                 batch.indices().data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

namespace {

// Where the title and the scale bar go [output pixels, row 0 at the top].
struct Overlay {
  std::string title;
  int title_x = 0, title_baseline = 0;
  int title_panel[4] = {0, 0, 0, 0};  // x0, y0, x1, y1
  bool scale_bar = false;
  std::string bar_label;
  int label_x = 0, label_baseline = 0;
  int bar_x0 = 0, bar_x1 = 0, bar_bottom = 0, bar_thickness = 0, tick_top = 0;
  int bar_panel[4] = {0, 0, 0, 0};
};

}  // namespace

struct GlRenderer::Impl {
  RenderOptions opt;
  int fb_w = 0, fb_h = 0;
  std::unique_ptr<GlContext> ctx;
  // The layers are drawn into an off-screen framebuffer object (fbo, rbo) that covers only
  // the bounding box of the regions that hold something (its top-left corner is
  // framebuffer pixel org_x, org_y; its size rb_w × rb_h is that box's rounded up to 64
  // pixels, so it is reallocated only now and then). llvmpipe clears, and the regions are
  // read back into fb, only there. The context's own framebuffer (OSMesa would copy it out
  // whole after every frame) is a 16 × 16 dummy or none (GlContext). The projection depends on the regions alone,
  // so the pixels do not depend on earlier frames.
  GLuint fbo = 0, rbo = 0;
  int rb_w = 0, rb_h = 0, org_x = 0, org_y = 0;
  std::vector<std::uint8_t> fb;  // rb_w × rb_h RGBA, as GL stores it: bottom row first
  FramebufferView fbView() const {
    return {fb.data() + static_cast<std::size_t>(rb_h - 1) * rb_w * 4, -static_cast<std::ptrdiff_t>(rb_w) * 4,
            org_x, org_y};
  }
  std::vector<PixelRect> regions;  // output pixels
  Image image;
  Image background;        // grid and background colour for background_view
  CameraView background_view{{0, 0}, 0};  // mpp 0: not painted yet
  // The static layers (leader path, obstacles, walls) are drawn once and composited over
  // the grid into `baked`, which then serves as every frame's background while the view
  // and these layers stay the same (StaticKey). Only the moving layers are drawn per frame.
  Image baked;
  std::uint64_t baked_generation = 0;  // counts bakeStatic calls
  // `image` equals `baked` outside `dirty` (what the last frame drew: its regions and its
  // panels with their text) when image_generation == baked_generation: the next frame
  // restores only those pixels instead of copying the whole background.
  std::uint64_t image_generation = 0;
  std::vector<PixelRect> dirty;
  struct StaticKey {
    bool valid = false;
    CameraView view{{0, 0}, 0};
    std::vector<Point> leader_path;
    std::vector<SceneObstacle> polygons;
    std::vector<SceneCircle> circles;
  } baked_key;
  TriangleBatch statics;  // leader path, obstacles, walls
  TriangleBatch under;  // moving layers below the robots
  TriangleBatch over;   // collision marks and the leader
  std::unique_ptr<RobotSprites> sprites;  // needs the context: made in Renderer()
  FontFace font;
  std::vector<PixelPoint> pts;  // scratch for polylines

  Impl(const RenderOptions& o, const std::string& font_path)
      : opt(o), font(font_path, std::clamp(static_cast<int>(std::lround(o.height * 0.025)), 10, 64)) {}

  Transform transform(const CameraView& view) const;
  bool bakedMatches(const Scene& s, const CameraView& view) const;
  void bakeStatic(const Scene& s, const CameraView& view);
  void drawStatic(const Scene& s, const CameraView& view);
  void drawScene(const Scene& s, const CameraView& view);
  void worldPolyline(TriangleBatch& b, const Transform& X, const std::vector<Point>& world, float width,
                     palette::Rgba8 c, bool closed, float a0 = 1.0f, float a1 = 1.0f, float min_step = 0.0f);
  void releaseGlObjects();
  bool resizeRenderbuffer(int w, int h);
  void beginPass();
  void endPass(const char* what);
  void addRegion(float x0, float y0, float x1, float y1);
  void mergeRegions();
  Overlay layoutOverlay(const Scene& s, const CameraView& view);
  void drawOverlayPanels(const Overlay& ov);
  void drawOverlayText(const Overlay& ov);
  void restoreBackground();
  void finishFrame(const Overlay& ov);
};

GlRenderer::GlRenderer(const RenderOptions& options, std::unique_ptr<GlContext> context) {
  impl_ = std::make_unique<Impl>(options, locateFont());
  Impl& m = *impl_;
  m.ctx = std::move(context);
  m.fb_w = options.width * options.supersample;
  m.fb_h = options.height * options.supersample;
  m.image.width = options.width;
  m.image.height = options.height;
  m.image.rgba.assign(static_cast<std::size_t>(options.width) * options.height * 4, 0);
  const std::string gl = m.ctx->name();
  auto fail = [&](const std::string& what) {
    m.releaseGlObjects();
    throw std::runtime_error("OpenGL (" + gl + "): " + what);
  };
  if (!m.ctx->makeCurrent()) fail("could not make its context current");
  glGenRenderbuffers(1, &m.rbo);
  glGenFramebuffers(1, &m.fbo);
  if (!m.resizeRenderbuffer(std::min(m.fb_w, 64), std::min(m.fb_h, 64)))
    fail("could not make an off-screen framebuffer");
  try {
    m.sprites = std::make_unique<RobotSprites>();
  } catch (const std::exception& e) {
    fail(e.what());
  }
  m.ctx->doneCurrent();
}

GlRenderer::~GlRenderer() {
  // GL objects are deleted in their own context, which may not be current here; the
  // context itself goes with impl_.
  if (impl_ && impl_->ctx && impl_->ctx->makeCurrent()) {
    impl_->releaseGlObjects();
    impl_->ctx->doneCurrent();
  }
}

void GlRenderer::Impl::releaseGlObjects() {
  sprites.reset();
  if (fbo != 0) glDeleteFramebuffers(1, &fbo);
  if (rbo != 0) glDeleteRenderbuffers(1, &rbo);
  fbo = rbo = 0;
}

// RGBA8, the layout glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) copies without conversion.
bool GlRenderer::Impl::resizeRenderbuffer(int w, int h) {
  glBindRenderbuffer(GL_RENDERBUFFER, rbo);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo);
  rb_w = w;
  rb_h = h;
  fb.resize(static_cast<std::size_t>(w) * h * 4);
  return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE && glGetError() == GL_NO_ERROR;
}

Transform GlRenderer::Impl::transform(const CameraView& view) const {
  const double ss = opt.supersample;
  return {view.center.x, view.center.y, ss / view.meters_per_pixel, 0.5 * fb_w, 0.5 * fb_h};
}

namespace {

// Bitwise equality of trivially copyable elements (NaN equals itself, so a scene with a
// non-finite point does not force a redraw of the static layers every frame).
template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  static_assert(std::is_trivially_copyable_v<T>);
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

bool GlRenderer::Impl::bakedMatches(const Scene& s, const CameraView& view) const {
  const StaticKey& k = baked_key;
  if (!k.valid || std::memcmp(&k.view, &view, sizeof view) != 0) return false;
  if (!sameBits(k.leader_path, s.leader_path) || !sameBits(k.circles, s.circles)) return false;
  if (k.polygons.size() != s.polygons.size()) return false;
  for (std::size_t i = 0; i < s.polygons.size(); ++i) {
    if (k.polygons[i].closed_solid != s.polygons[i].closed_solid ||
        !sameBits(k.polygons[i].outline, s.polygons[i].outline))
      return false;
  }
  return true;
}

// A polyline given in world coordinates, through the scratch `pts` (TriangleBatch::polyline).
void GlRenderer::Impl::worldPolyline(TriangleBatch& b, const Transform& X, const std::vector<Point>& world, float width,
                                   palette::Rgba8 c, bool closed, float a0, float a1, float min_step) {
  pts.clear();
  for (const auto& p : world) pts.push_back(X(p));  // non-finite points are skipped there
  b.polyline(pts, width, c, closed, a0, a1, min_step);
}

// The layers that do not move: the leader's path, obstacles and walls, into `statics`.
void GlRenderer::Impl::drawStatic(const Scene& s, const CameraView& view) {
  const Transform X = transform(view);
  const float px = static_cast<float>(opt.supersample);  // one output pixel in framebuffer pixels
  TriangleBatch& b = statics;
  b.clear();
  using palette::toRgba8;
  auto polyline = [&](const std::vector<Point>& world, auto... style) { worldPolyline(b, X, world, style...); };

  // Leader path: thin, under everything that moves.
  if (s.leader_path.size() >= 2) polyline(s.leader_path, 1.5f * px, toRgba8(palette::kLeaderPath), false);

  // Obstacles: filled polygons with an outline centred on the boundary; circles likewise.
  {
    const auto fill = toRgba8(palette::kObstacleFill);
    const auto edge = toRgba8(palette::kObstacleOutline);
    const auto wall = toRgba8(palette::kWall);
    const float edge_w = 2.0f * px;
    for (const auto& o : s.polygons) {
      if (!o.closed_solid) continue;
      for (const auto& t : triangulatePolygon(o.outline)) {
        const Point &p0 = o.outline[t[0]], &p1 = o.outline[t[1]], &p2 = o.outline[t[2]];
        if (finite(p0) && finite(p1) && finite(p2)) b.triangle(X(p0), X(p1), X(p2), fill);
      }
      polyline(o.outline, edge_w, edge, true);
    }
    for (const auto& c : s.circles) {
      if (!finite(c.center) || !(c.radius > 0) || !std::isfinite(c.radius)) continue;
      const float r = static_cast<float>(c.radius * X.scale);
      const int n = TriangleBatch::segmentsFor(r);
      const float ri = std::max(0.0f, r - 0.5f * edge_w);
      b.disk(X(c.center), ri, n, fill);
      b.ring(X(c.center), ri, r + 0.5f * edge_w, n, edge);
    }
    // Walls have no thickness in the simulation: draw them 4 px or 15 cm wide, whichever
    // is more, with round joints so corners look closed.
    const float wall_w = std::max(4.0f * px, static_cast<float>(0.15 * X.scale));
    for (const auto& o : s.polygons) {
      if (o.closed_solid) continue;
      polyline(o.outline, wall_w, wall, false);
      for (const auto& p : o.outline)
        if (finite(p)) b.disk(X(p), 0.5f * wall_w, TriangleBatch::segmentsFor(0.5f * wall_w), wall);
    }
  }
}

void GlRenderer::Impl::drawScene(const Scene& s, const CameraView& view) {
  const Transform X = transform(view);
  const float px = static_cast<float>(opt.supersample);  // one output pixel in framebuffer pixels
  TriangleBatch& b = under;
  b.clear();
  over.clear();
  sprites->clear();
  using palette::toRgba8;

  // Marker sizes follow the robots' size on screen so that a dense swarm and a sparse one
  // both look proportionate: r_typ is the mean robot radius [output px], clamped.
  double r_sum = 0.0;
  int r_count = 0;
  for (const auto& r : s.robots)
    if (std::isfinite(r.radius) && r.radius > 0) { r_sum += r.radius; ++r_count; }
  const float r_typ = static_cast<float>(std::clamp(
      r_count > 0 ? r_sum / r_count / view.meters_per_pixel : 8.0, 4.0, 30.0));

  auto polyline = [&](const std::vector<Point>& world, auto... style) { worldPolyline(b, X, world, style...); };

  // Trails: fading from transparent (oldest) to the trail colour (newest). Points closer
  // than 4 output px to the previous kept one are skipped: invisible on a smooth path, and
  // llvmpipe's cost is per triangle (a 1,000-robot run with dense trails is mostly trails).
  {
    const float w = std::clamp(0.3f * r_typ, 1.5f, 5.0f) * px;
    for (std::size_t i = 0; i < s.trails.size(); ++i) {
      const int group = i < s.robots.size() ? s.robots[i].group : 0;
      polyline(s.trails[i], w, toRgba8(palette::trail(group)), false, 0.0f, 1.0f, 4.0f * px);
    }
  }

  if (opt.show_rays) {
    const auto c = toRgba8(palette::kRay);
    for (const auto& [from, to] : s.rays) {
      if (!finite(from) || !finite(to)) continue;
      pts.assign({X(from), X(to)});
      b.polyline(pts, 1.0f * px, c, false);
    }
  }

  if (!s.sensed_points.empty()) {
    const float r = std::max(1.5f, 0.15f * r_typ) * px;
    const int n = TriangleBatch::segmentsFor(r);
    const auto c = toRgba8(palette::kSensedPoint);
    for (const auto& p : s.sensed_points)
      if (finite(p)) b.disk(X(p), r, n, c);
  }

  // Formation places q_VL + o_i: small "+" crosses.
  {
    const float arm = std::max(3.0f, 0.45f * r_typ) * px;
    const float hw = 0.75f * px;
    const auto c = toRgba8(palette::kFormationPlace);
    for (const auto& p : s.formation_places) {
      if (!finite(p)) continue;
      const PixelPoint q = X(p);
      b.rect(q.x - arm, q.y - hw, q.x + arm, q.y + hw, c);
      b.rect(q.x - hw, q.y - arm, q.x + hw, q.y - hw, c);  // upper arm
      b.rect(q.x - hw, q.y + hw, q.x + hw, q.y + arm, c);           // lower arm
    }
  }

  // Neighbour links, handle to handle.
  {
    const float w = std::clamp(0.12f * r_typ, 1.0f, 2.5f) * px;
    const auto c = toRgba8(palette::kLink);
    const int n = static_cast<int>(s.robots.size());
    for (const auto& [i, j] : s.links) {
      if (i < 0 || j < 0 || i >= n || j >= n || i == j) continue;
      const Point a = s.robots[static_cast<std::size_t>(i)].p_WH;
      const Point e = s.robots[static_cast<std::size_t>(j)].p_WH;
      if (!finite(a) || !finite(e)) continue;
      pts.assign({X(a), X(e)});
      b.polyline(pts, w, c, false);
    }
  }

  // Robots. A robot whose disk is entirely outside the framebuffer is skipped.
  auto visible = [&](PixelPoint c, float r) {
    return c.x + r >= 0 && c.y + r >= 0 && c.x - r <= fb_w && c.y - r <= fb_h;
  };
  {
    const auto halo = toRgba8(palette::kCollisionHalo);
    for (const auto& r : s.robots) {  // halos first, so no halo covers another robot
      if (!r.colliding || !finite(r.p_WA) || !(r.radius > 0) || !std::isfinite(r.radius)) continue;
      const float rr = static_cast<float>(r.radius * X.scale);
      const PixelPoint c = X(r.p_WA);
      if (!visible(c, 1.5f * rr + 3 * px)) continue;
      b.ring(c, rr, 1.35f * rr + 2.0f * px, TriangleBatch::segmentsFor(1.35f * rr + 2.0f * px), halo);
    }
  }
  const auto collision = toRgba8(palette::kCollision);
  for (const auto& r : s.robots) {
    if (!finite(r.p_WA) || !std::isfinite(r.theta) || !(r.radius > 0) || !std::isfinite(r.radius))
      continue;
    RobotSprite g;
    g.radius = static_cast<float>(r.radius * X.scale);
    g.center = X(r.p_WA);
    if (!visible(g.center, 1.2f * g.radius)) continue;
    g.theta = static_cast<float>(r.theta);
    g.handle = finite(r.p_WH) ? X(r.p_WH) : g.center;
    g.fill = toRgba8(palette::robot(r.group));
    g.mark = toRgba8(palette::robotOutline(r.group));
    g.outline = r.colliding ? collision : g.mark;
    // Rim: 10 % of the radius clamped to 1..3 output px (and at most half the radius).
    g.outline_width = std::min(std::clamp(0.1f * g.radius, 1.0f * px, 3.0f * px), 0.5f * g.radius);
    g.wheel_half_width = std::max(0.11f * g.radius, 0.5f * px);
    g.handle_radius = std::max(0.1f * g.radius, 1.2f * px);
    g.handle_ring = std::max(0.04f * g.radius, 0.5f * px);
    if (!finite(r.p_WH)) g.handle_radius = g.handle_ring = 0.0f;  // no handle to show
    sprites->add(g);
  }

  // Collision marks: a red ring with a red dot, over the robots so they stay visible.
  TriangleBatch& top = over;
  {
    const float rr = std::max(4.0f, 0.45f * r_typ) * px;
    const float w = std::max(1.5f * px, 0.12f * rr);
    const int n = TriangleBatch::segmentsFor(rr);
    for (const auto& p : s.collision_marks) {
      if (!finite(p)) continue;
      const PixelPoint q = X(p);
      top.ring(q, rr - w, rr, n, collision);
      top.disk(q, 0.35f * rr, n, collision);
    }
  }

  // Virtual leader: a gold five-pointed star with a dark rim, on top of everything.
  if (s.has_leader && finite(s.leader)) {
    const PixelPoint c = X(s.leader);
    const float outer = std::max(7.0f, 1.1f * r_typ) * px;
    const float rim = std::max(1.5f * px, 0.1f * outer);
    auto star = [&](float ro, palette::Rgba8 col) {
      const float ri = 0.45f * ro;
      for (int k = 0; k < 10; ++k) {
        const double a0 = std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const double a1 = a0 + std::numbers::pi / 5;
        const float r0 = (k % 2 == 0) ? ro : ri, r1 = (k % 2 == 0) ? ri : ro;
        top.triangle(c,
                   {c.x + r0 * static_cast<float>(std::cos(a0)), c.y - r0 * static_cast<float>(std::sin(a0))},
                   {c.x + r1 * static_cast<float>(std::cos(a1)), c.y - r1 * static_cast<float>(std::sin(a1))},
                   col);
      }
    };
    star(outer + rim, toRgba8(palette::kLeaderOutline));
    star(outer, toRgba8(palette::kLeaderFill));
  }
}

// Adds the output pixels that the framebuffer box [x0, x1] × [y0, y1] touches, with a
// pixel of margin (nothing if the box is empty or off the picture).
void GlRenderer::Impl::addRegion(float x0, float y0, float x1, float y1) {
  if (!(x0 <= x1 && y0 <= y1)) return;
  const float ss = static_cast<float>(opt.supersample);
  auto lo = [&](float v, int size) {
    return static_cast<int>(std::clamp(std::floor(v / ss) - 1.0f, 0.0f, static_cast<float>(size)));
  };
  auto hi = [&](float v, int size) {
    return static_cast<int>(std::clamp(std::ceil(v / ss) + 1.0f, 0.0f, static_cast<float>(size)));
  };
  const PixelRect r{lo(x0, opt.width), lo(y0, opt.height), hi(x1, opt.width), hi(y1, opt.height)};
  if (r.x0 < r.x1 && r.y0 < r.y1) regions.push_back(r);
}

// Replaces overlapping regions by their bounding box, so no pixel is cleared or read twice.
void GlRenderer::Impl::mergeRegions() {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < regions.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < regions.size(); ++j) {
        PixelRect& a = regions[i];
        const PixelRect& b = regions[j];
        if (a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) {
          a = {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
          regions.erase(regions.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          break;
        }
      }
    }
  }
}

namespace {

void extendBounds(const TriangleBatch& b, std::size_t from, float& x0, float& y0, float& x1, float& y1) {
  const auto& v = b.vertices();
  for (std::size_t i = from; i < v.size(); ++i) {
    x0 = std::min(x0, v[i].x);
    y0 = std::min(y0, v[i].y);
    x1 = std::max(x1, v[i].x);
    y1 = std::max(y1, v[i].y);
  }
}

constexpr float kEmpty = std::numeric_limits<float>::infinity();

}  // namespace

// Fits the renderbuffer to the regions (not empty), sets up the framebuffer-pixel
// projection and "over" blending onto transparent black, and clears.
void GlRenderer::Impl::beginPass() {
  PixelRect u = regions.front();
  for (const PixelRect& r : regions)
    u = {std::min(u.x0, r.x0), std::min(u.y0, r.y0), std::max(u.x1, r.x1), std::max(u.y1, r.y1)};
  const int ss = opt.supersample;
  org_x = u.x0 * ss;
  org_y = u.y0 * ss;
  auto round64 = [](int v, int limit) { return std::min((v + 63) / 64 * 64, std::max(v, limit)); };
  const int w = round64((u.x1 - u.x0) * ss, fb_w), h = round64((u.y1 - u.y0) * ss, fb_h);
  if ((w != rb_w || h != rb_h) && !resizeRenderbuffer(w, h))
    throw std::runtime_error("OpenGL (" + std::string(ctx->name()) + ") could not make a " + std::to_string(w) +
                             "x" + std::to_string(h) + " framebuffer");
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, rb_w, rb_h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Framebuffer pixels, y down, the renderbuffer's top-left corner at (org_x, org_y).
  glOrtho(org_x, org_x + rb_w, org_y + rb_h, org_y, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glShadeModel(GL_SMOOTH);
  // Layers are drawn onto transparent black with "over" blending that leaves
  // premultiplied colour and coverage alpha; resolveOver() then composites the box-filtered
  // result over the CPU-painted background and grid.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  // All of it: llvmpipe clears whole tiles cheaply, but a scissored clear (only the
  // regions) is drawn with a shader and costs 2-3× more.
  glClear(GL_COLOR_BUFFER_BIT);
}

// Reads the regions back into fb (which waits for llvmpipe) and reports a GL error.
void GlRenderer::Impl::endPass(const char* what) {
  const int ss = opt.supersample;
  glPixelStorei(GL_PACK_ROW_LENGTH, rb_w);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  for (const PixelRect& r : regions) {
    const int x = r.x0 * ss - org_x;
    const int gl_row = rb_h - (r.y1 * ss - org_y);  // the region's bottom row, counted from the bottom
    const std::size_t at = (static_cast<std::size_t>(gl_row) * rb_w + static_cast<std::size_t>(x)) * 4;
    glReadPixels(x, gl_row, (r.x1 - r.x0) * ss, (r.y1 - r.y0) * ss, GL_RGBA, GL_UNSIGNED_BYTE, fb.data() + at);
  }
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(err));
    throw std::runtime_error(std::string(what) + ": OpenGL (" + ctx->name() + ") error " + code);
  }
}

// Draws the static layers and composites them over the grid into `baked`, the background
// of the frames that follow. Their pixels are the same as when they were drawn with the
// moving layers in one pass, except where a moving layer's anti-aliased edge overlaps one
// (composited after the box filter instead of before it: a rounding-level difference).
void GlRenderer::Impl::bakeStatic(const Scene& s, const CameraView& view) {
  baked_key.valid = false;
  if (background_view.center.x != view.center.x || background_view.center.y != view.center.y ||
      background_view.meters_per_pixel != view.meters_per_pixel) {
    paintBackground(background, opt.width, opt.height, view);
    background_view = view;
  }
  drawStatic(s, view);
  regions.clear();
  if (!statics.indices().empty()) {
    float x0 = kEmpty, y0 = kEmpty, x1 = -kEmpty, y1 = -kEmpty;
    extendBounds(statics, 0, x0, y0, x1, y1);
    addRegion(x0, y0, x1, y1);
  }
  if (regions.empty()) {
    baked = background;
  } else {
    beginPass();
    drawBatch(statics);
    endPass("rendering the static layers");
    resolveOver(fbView(), opt.supersample, background, baked, regions);
  }
  ++baked_generation;
  baked_key.view = view;
  baked_key.leader_path = s.leader_path;
  baked_key.polygons = s.polygons;
  baked_key.circles = s.circles;
  baked_key.valid = true;
}

// The camera was checked by Renderer::render.
const Image& GlRenderer::render(const Scene& scene, const CameraView& view) {
  Impl& m = *impl_;
  if (!m.ctx->makeCurrent())
    throw std::runtime_error("rendering a frame: OpenGL (" + std::string(m.ctx->name()) +
                             ") could not make its context current");
  // Released on every way out, so that the next frame may be drawn on another thread.
  struct Done {
    GlContext& c;
    ~Done() { c.doneCurrent(); }
  } done{*m.ctx};

  if (!m.bakedMatches(scene, view)) m.bakeStatic(scene, view);

  const Overlay ov = m.layoutOverlay(scene, view);
  m.drawScene(scene, view);
  // Regions: what moves (with the collision marks and the leader), and the two panels.
  m.regions.clear();
  {
    float x0 = kEmpty, y0 = kEmpty, x1 = -kEmpty, y1 = -kEmpty;
    extendBounds(m.under, 0, x0, y0, x1, y1);
    extendBounds(m.over, 0, x0, y0, x1, y1);
    m.sprites->extendBounds(x0, y0, x1, y1);
    m.addRegion(x0, y0, x1, y1);
  }
  m.mergeRegions();
  if (m.regions.empty()) {  // nothing moves in the picture
    m.restoreBackground();
    m.finishFrame(ov);
    return m.image;
  }

  m.beginPass();
  drawBatch(m.under);
  // Every robot pixel the shader keeps is opaque: no blending (saves llvmpipe a read
  // of the destination per fragment).
  glDisable(GL_BLEND);
  m.sprites->draw(palette::toRgba8(palette::kWheel), palette::toRgba8(palette::kHandleDot));
  glEnable(GL_BLEND);
  drawBatch(m.over);
  m.endPass("rendering a frame");
  m.restoreBackground();
  resolveRegions(m.fbView(), m.opt.supersample, m.baked, m.image, m.regions);
  m.finishFrame(ov);
  return m.image;
}

// Makes `image` the background (`baked`): all of it after a new bake, else only the
// pixels the last frame drew on.
void GlRenderer::Impl::restoreBackground() {
  if (image_generation != baked_generation || image.rgba.size() != baked.rgba.size()) {
    image = baked;
    image_generation = baked_generation;
    return;
  }
  for (const PixelRect& r : dirty) {
    const auto n = static_cast<std::size_t>(r.x1 - r.x0) * 4;
    for (int y = r.y0; y < r.y1; ++y)
      std::memcpy(image.rgba.data() + image.offset(r.x0, y), baked.rgba.data() + baked.offset(r.x0, y), n);
  }
}

// Panels and text over the picture, and what the next frame must restore.
void GlRenderer::Impl::finishFrame(const Overlay& ov) {
  drawOverlayPanels(ov);  // at output resolution, over everything
  drawOverlayText(ov);    // over its panels
  dirty = regions;
  // The panels, with a margin of a font size for glyphs that overhang them.
  const int m = font.pixelSize();
  auto add = [&](const int r[4]) {
    dirty.push_back({std::max(r[0] - m, 0), std::max(r[1] - m, 0), std::min(r[2] + m, opt.width),
                     std::min(r[3] + m, opt.height)});
  };
  add(ov.title_panel);
  if (ov.scale_bar) add(ov.bar_panel);
  for (PixelRect& r : dirty) {
    r.x0 = std::clamp(r.x0, 0, opt.width);
    r.x1 = std::clamp(r.x1, r.x0, opt.width);
    r.y0 = std::clamp(r.y0, 0, opt.height);
    r.y1 = std::clamp(r.y1, r.y0, opt.height);
  }
}

Overlay GlRenderer::Impl::layoutOverlay(const Scene& s, const CameraView& view) {
  Overlay ov;
  char time_buf[64];
  std::snprintf(time_buf, sizeof time_buf, "t = %.2f s", s.time);
  ov.title = s.title.empty() ? std::string(time_buf) : s.title + "   " + time_buf;
  const int fs = font.pixelSize();
  const int pad = std::max(6, static_cast<int>(std::lround(opt.height * 0.018)));
  const int inset = std::max(3, static_cast<int>(std::lround(0.4 * fs)));
  const int line_h = font.ascender() + font.descender();
  ov.title_x = pad + inset;
  ov.title_baseline = pad + inset + font.ascender();
  ov.title_panel[0] = pad;
  ov.title_panel[1] = pad;
  ov.title_panel[2] = pad + 2 * inset + font.textWidth(ov.title);
  ov.title_panel[3] = pad + 2 * inset + line_h;

  ov.scale_bar = opt.show_scale_bar;
  if (ov.scale_bar) {
    // A round length (1, 2 or 5 × 10^k m) of at most a fifth of the picture's width.
    const double bar_m = roundDown125(0.2 * opt.width * view.meters_per_pixel);
    ov.bar_label = formatMetres(bar_m);
    const int bar_px = static_cast<int>(std::lround(bar_m / view.meters_per_pixel));
    ov.bar_thickness = std::max(3, static_cast<int>(std::lround(0.22 * fs)));
    ov.bar_bottom = opt.height - pad - inset;
    ov.tick_top = ov.bar_bottom - 2 * ov.bar_thickness - ov.bar_thickness / 2;
    ov.bar_x0 = pad + inset;
    ov.bar_x1 = ov.bar_x0 + bar_px;
    const int label_w = font.textWidth(ov.bar_label);
    ov.label_x = ov.bar_x0 + std::max(0, (bar_px - label_w) / 2);
    ov.label_baseline = ov.tick_top - std::max(2, fs / 4) - font.descender();
    ov.bar_panel[0] = pad;
    ov.bar_panel[1] = ov.label_baseline - font.ascender() - inset;
    ov.bar_panel[2] = pad + 2 * inset + std::max(bar_px, label_w);
    ov.bar_panel[3] = opt.height - pad;
  }
  return ov;
}

namespace {

// Blends colour c over img in [x0, x1) × [y0, y1) [output pixels, row 0 at the top], each
// pixel weighted by the part of it the rectangle covers (the same as drawing the rectangle
// into the supersampled framebuffer and box-filtering, up to rounding).
void blendRect(Image& img, float x0, float y0, float x1, float y1, palette::Rgba8 c) {
  x0 = std::max(x0, 0.0f);
  y0 = std::max(y0, 0.0f);
  x1 = std::min(x1, static_cast<float>(img.width));
  y1 = std::min(y1, static_cast<float>(img.height));
  if (!(x0 < x1 && y0 < y1)) return;
  auto cover = [](int i, float a, float b) {
    return std::clamp(std::min(b, i + 1.0f) - std::max(a, static_cast<float>(i)), 0.0f, 1.0f);
  };
  for (int row = static_cast<int>(y0); row < static_cast<int>(std::ceil(y1)); ++row) {
    const float cy = cover(row, y0, y1);
    std::uint8_t* d = img.rgba.data() + img.offset(0, row);
    for (int col = static_cast<int>(x0); col < static_cast<int>(std::ceil(x1)); ++col) {
      // Blend weight in 0..255·255: coverage × alpha, as FontFace::draw blends glyphs.
      const unsigned w = static_cast<unsigned>(std::lround(cy * cover(col, x0, x1) * 255.0f)) * c[3];
      std::uint8_t* p = d + 4 * col;
      for (int ch = 0; ch < 3; ++ch)
        p[ch] = static_cast<std::uint8_t>((c[ch] * w + p[ch] * (255u * 255u - w) + 255u * 255u / 2) / (255u * 255u));
    }
  }
}

}  // namespace

// The title panel and the scale bar, blended into the output picture (their edges lie on
// whole pixels, except maybe the ticks' inner edges).
void GlRenderer::Impl::drawOverlayPanels(const Overlay& ov) {
  const auto panel = palette::toRgba8(palette::kTextPanel);
  auto rect = [&](const int r[4], palette::Rgba8 c) {
    blendRect(image, static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2]),
              static_cast<float>(r[3]), c);
  };
  rect(ov.title_panel, panel);
  if (!ov.scale_bar) return;
  rect(ov.bar_panel, panel);
  const auto c = palette::toRgba8(palette::kScaleBar);
  const float x0 = static_cast<float>(ov.bar_x0), x1 = static_cast<float>(ov.bar_x1);
  const float bottom = static_cast<float>(ov.bar_bottom);
  const float top = static_cast<float>(ov.bar_bottom - ov.bar_thickness);
  const float tick_top = static_cast<float>(ov.tick_top);
  const float tick_w = std::max(1.0f, 0.5f * ov.bar_thickness);
  blendRect(image, x0, top, x1, bottom, c);                // the bar
  blendRect(image, x0, tick_top, x0 + tick_w, top, c);     // end ticks, above the bar
  blendRect(image, x1 - tick_w, tick_top, x1, top, c);
}

void GlRenderer::Impl::drawOverlayText(const Overlay& ov) {
  font.draw(image, ov.title_x, ov.title_baseline, ov.title, palette::kText);
  if (ov.scale_bar) font.draw(image, ov.label_x, ov.label_baseline, ov.bar_label, palette::kText);
}

}  // namespace formsim::render
