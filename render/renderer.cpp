#include "render/renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/palette.hpp"
#include "render/text.hpp"
#include "render/triangle_batch.hpp"
#include "render/triangulate.hpp"

namespace formsim::render {

namespace {

constexpr int kMaxFramebuffer = 16384;  // OSMesa's OSMESA_MAX_WIDTH/HEIGHT in Mesa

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

// Box filter of ss × ss framebuffer pixels into one output pixel, alpha forced opaque.
template <int SS>
void downsample(const std::uint8_t* fb, int out_w, int out_h, std::uint8_t* out) {
  const int fb_w = out_w * SS;
  std::vector<std::uint32_t> acc(static_cast<std::size_t>(out_w) * 3);
  constexpr std::uint32_t n = SS * SS;
  for (int y = 0; y < out_h; ++y) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int sy = 0; sy < SS; ++sy) {
      const std::uint8_t* row = fb + (static_cast<std::size_t>(y) * SS + sy) * fb_w * 4;
      for (int x = 0; x < out_w; ++x) {
        std::uint32_t* a = &acc[static_cast<std::size_t>(x) * 3];
        const std::uint8_t* px = row + static_cast<std::size_t>(x) * SS * 4;
        for (int sx = 0; sx < SS; ++sx) {
          a[0] += px[sx * 4 + 0];
          a[1] += px[sx * 4 + 1];
          a[2] += px[sx * 4 + 2];
        }
      }
    }
    std::uint8_t* o = out + static_cast<std::size_t>(y) * out_w * 4;
    for (int x = 0; x < out_w; ++x) {
      const std::uint32_t* a = &acc[static_cast<std::size_t>(x) * 3];
      o[x * 4 + 0] = static_cast<std::uint8_t>((a[0] + n / 2) / n);
      o[x * 4 + 1] = static_cast<std::uint8_t>((a[1] + n / 2) / n);
      o[x * 4 + 2] = static_cast<std::uint8_t>((a[2] + n / 2) / n);
      o[x * 4 + 3] = 255;
    }
  }
}

}  // namespace

void validate(const RenderOptions& o) {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("RenderOptions: " + what);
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
}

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

struct Renderer::Impl {
  RenderOptions opt;
  int fb_w = 0, fb_h = 0;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> fb;
  Image image;
  TriangleBatch batch;
  FontFace font;
  std::vector<PixelPoint> pts;  // scratch for polylines

  Impl(const RenderOptions& o, const std::string& font_path)
      : opt(o), font(font_path, std::clamp(static_cast<int>(std::lround(o.height * 0.025)), 10, 64)) {}

  void drawScene(const Scene& s, const CameraView& view);
  Overlay layoutOverlay(const Scene& s, const CameraView& view);
  void drawOverlayPanels(const Overlay& ov);
  void drawOverlayText(const Overlay& ov);
};

Renderer::Renderer(const RenderOptions& options) {
  validate(options);
  impl_ = std::make_unique<Impl>(options, locateFont());
  Impl& m = *impl_;
  m.fb_w = options.width * options.supersample;
  m.fb_h = options.height * options.supersample;
  m.fb.assign(static_cast<std::size_t>(m.fb_w) * m.fb_h * 4, 0);
  m.image.width = options.width;
  m.image.height = options.height;
  m.image.rgba.assign(static_cast<std::size_t>(options.width) * options.height * 4, 0);
  // No depth, stencil or accumulation buffers: layers are composited in draw order.
  m.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (m.ctx == nullptr) throw std::runtime_error("Renderer: OSMesa could not create a context");
  if (!OSMesaMakeCurrent(m.ctx, m.fb.data(), GL_UNSIGNED_BYTE, m.fb_w, m.fb_h)) {
    OSMesaDestroyContext(m.ctx);
    m.ctx = nullptr;
    throw std::runtime_error("Renderer: OSMesa could not bind a " + std::to_string(m.fb_w) +
                             "x" + std::to_string(m.fb_h) + " framebuffer");
  }
}

Renderer::~Renderer() {
  if (impl_ && impl_->ctx != nullptr) {
    if (OSMesaGetCurrentContext() == impl_->ctx)
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
  }
}

const RenderOptions& Renderer::options() const { return impl_->opt; }

std::array<int, 2> Renderer::worldToPixel(const CameraView& view, Point p) const {
  const double col = 0.5 * impl_->opt.width + (p.x - view.center.x) / view.meters_per_pixel;
  const double row = 0.5 * impl_->opt.height - (p.y - view.center.y) / view.meters_per_pixel;
  return {static_cast<int>(std::floor(col)), static_cast<int>(std::floor(row))};
}

void Renderer::Impl::drawScene(const Scene& s, const CameraView& view) {
  const double ss = opt.supersample;
  const Transform X{view.center.x, view.center.y, ss / view.meters_per_pixel, 0.5 * fb_w,
                    0.5 * fb_h};
  const float px = static_cast<float>(ss);  // one output pixel in framebuffer pixels
  TriangleBatch& b = batch;
  b.clear();
  using palette::toRgba8;

  // Marker sizes follow the robots' size on screen so that a dense swarm and a sparse one
  // both look proportionate: r_typ is the mean robot radius [output px], clamped.
  double r_sum = 0.0;
  int r_count = 0;
  for (const auto& r : s.robots)
    if (std::isfinite(r.radius) && r.radius > 0) { r_sum += r.radius; ++r_count; }
  const float r_typ = static_cast<float>(std::clamp(
      r_count > 0 ? r_sum / r_count / view.meters_per_pixel : 8.0, 4.0, 30.0));

  auto polyline = [&](const std::vector<Point>& world, float width, palette::Rgba8 c,
                      bool closed, float a0 = 1.0f, float a1 = 1.0f) {
    pts.clear();
    for (const auto& p : world)
      if (finite(p)) pts.push_back(X(p));
    b.polyline(pts, width, c, closed, a0, a1);
  };

  // Grid: one line per metre (coarsened ×10 while lines would be closer than 8 px), every
  // 10th line darker. Lines are one output pixel wide.
  {
    double step = 1.0;
    while (step / view.meters_per_pixel < 8.0) step *= 10.0;
    const double half_w_m = 0.5 * opt.width * view.meters_per_pixel;
    const double half_h_m = 0.5 * opt.height * view.meters_per_pixel;
    const double x0 = std::ceil((view.center.x - half_w_m) / step);
    const double x1 = std::floor((view.center.x + half_w_m) / step);
    const double y0 = std::ceil((view.center.y - half_h_m) / step);
    const double y1 = std::floor((view.center.y + half_h_m) / step);
    const auto minor = toRgba8(palette::kGridMinor), major = toRgba8(palette::kGridMajor);
    if (x1 - x0 < 4000 && y1 - y0 < 4000) {
      for (double k = x0; k <= x1; k += 1.0) {
        const float x = X({k * step, 0.0}).x;
        const bool is_major = std::fmod(std::fabs(k), 10.0) == 0.0;
        b.rect(x - 0.5f * px, 0.0f, x + 0.5f * px, static_cast<float>(fb_h), is_major ? major : minor);
      }
      for (double k = y0; k <= y1; k += 1.0) {
        const float y = X({0.0, k * step}).y;
        const bool is_major = std::fmod(std::fabs(k), 10.0) == 0.0;
        b.rect(0.0f, y - 0.5f * px, static_cast<float>(fb_w), y + 0.5f * px, is_major ? major : minor);
      }
    }
  }

  // Leader path: thin, under everything that moves.
  if (s.leader_path.size() >= 2) polyline(s.leader_path, 1.5f * px, toRgba8(palette::kLeaderPath), false);

  // Trails: fading from transparent (oldest) to the trail colour (newest).
  {
    const float w = std::clamp(0.3f * r_typ, 1.5f, 5.0f) * px;
    for (std::size_t i = 0; i < s.trails.size(); ++i) {
      const int group = i < s.robots.size() ? s.robots[i].group : 0;
      polyline(s.trails[i], w, toRgba8(palette::trail(group)), false, 0.0f, 1.0f);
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
  const auto wheel = toRgba8(palette::kWheel);
  const auto dot = toRgba8(palette::kHandleDot);
  const auto collision = toRgba8(palette::kCollision);
  for (const auto& r : s.robots) {
    if (!finite(r.p_WA) || !std::isfinite(r.theta) || !(r.radius > 0) || !std::isfinite(r.radius))
      continue;
    const float rr = static_cast<float>(r.radius * X.scale);
    const PixelPoint c = X(r.p_WA);
    if (!visible(c, 1.2f * rr)) continue;
    const auto fill = toRgba8(palette::robot(r.group));
    const auto dark = toRgba8(palette::robotOutline(r.group));
    const int n = TriangleBatch::segmentsFor(rr);
    // Outline ring, 10 % of the radius clamped to 1..3 output px (thinner on tiny robots).
    const float ow = std::min(std::clamp(0.1f * rr, 1.0f * px, 3.0f * px), 0.5f * rr);
    b.ring(c, rr - ow, rr, n, r.colliding ? collision : dark);
    b.disk(c, rr - ow, n, fill);
    // Heading u and left normal l in framebuffer coordinates (y down, so sin flips).
    const float ux = static_cast<float>(std::cos(r.theta));
    const float uy = -static_cast<float>(std::sin(r.theta));
    const float lx = uy, ly = -ux;  // u rotated +90° on screen = world left
    auto at = [&](float fwd, float left) {
      return PixelPoint{c.x + fwd * ux + left * lx, c.y + fwd * uy + left * ly};
    };
    // Wheels: on the axle (through the centre, perpendicular to the heading) at ±radius.
    const float wl = 0.28f * rr, ww = std::max(0.11f * rr, 0.5f * px);
    for (const float side : {1.0f, -1.0f}) {
      const float o = side * rr;
      b.quad(at(-wl, o - ww), at(wl, o - ww), at(wl, o + ww), at(-wl, o + ww), wheel);
    }
    // Heading mark: a wedge from 0.4 r (leaving the centre in the fill colour) to 0.95 r.
    b.triangle(at(0.4f * rr, 0.3f * rr), at(0.95f * rr, 0.0f), at(0.4f * rr, -0.3f * rr), dark);
    // Handle point: a white dot with a dark ring.
    if (finite(r.p_WH)) {
      const PixelPoint h = X(r.p_WH);
      const float hr = std::max(0.13f * rr, 1.2f * px);
      const float hring = std::max(0.05f * rr, 0.6f * px);
      const int hn = TriangleBatch::segmentsFor(hr + hring);
      b.disk(h, hr, hn, dot);
      b.ring(h, hr, hr + hring, hn, dark);
    }
  }

  // Collision marks: a red ring with a red dot, over the robots so they stay visible.
  {
    const float rr = std::max(4.0f, 0.45f * r_typ) * px;
    const float w = std::max(1.5f * px, 0.12f * rr);
    const int n = TriangleBatch::segmentsFor(rr);
    for (const auto& p : s.collision_marks) {
      if (!finite(p)) continue;
      const PixelPoint q = X(p);
      b.ring(q, rr - w, rr, n, collision);
      b.disk(q, 0.35f * rr, n, collision);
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
        b.triangle(c,
                   {c.x + r0 * static_cast<float>(std::cos(a0)), c.y - r0 * static_cast<float>(std::sin(a0))},
                   {c.x + r1 * static_cast<float>(std::cos(a1)), c.y - r1 * static_cast<float>(std::sin(a1))},
                   col);
      }
    };
    star(outer + rim, toRgba8(palette::kLeaderOutline));
    star(outer, toRgba8(palette::kLeaderFill));
  }
}

const Image& Renderer::render(const Scene& scene, const CameraView& view) {
  if (!(std::isfinite(view.meters_per_pixel) && view.meters_per_pixel > 0) ||
      !finite(view.center)) {
    throw std::invalid_argument("Renderer::render: the camera needs a finite centre and "
                                "meters_per_pixel > 0 (got " +
                                std::to_string(view.meters_per_pixel) + ")");
  }
  Impl& m = *impl_;
  if (!OSMesaMakeCurrent(m.ctx, m.fb.data(), GL_UNSIGNED_BYTE, m.fb_w, m.fb_h))
    throw std::runtime_error("Renderer::render: OSMesa could not make its context current");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer = top of the picture

  const Overlay ov = m.layoutOverlay(scene, view);
  m.drawScene(scene, view);
  m.drawOverlayPanels(ov);

  glViewport(0, 0, m.fb_w, m.fb_h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, m.fb_w, m.fb_h, 0.0, -1.0, 1.0);  // framebuffer pixels, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const Color bg = palette::kBackground;
  glClearColor(bg.r, bg.g, bg.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  const auto& v = m.batch.vertices();
  if (!v.empty()) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(BatchVertex), &v[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(BatchVertex), &v[0].rgba[0]);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glFinish();

  switch (m.opt.supersample) {
    case 1: downsample<1>(m.fb.data(), m.opt.width, m.opt.height, m.image.rgba.data()); break;
    case 2: downsample<2>(m.fb.data(), m.opt.width, m.opt.height, m.image.rgba.data()); break;
    case 3: downsample<3>(m.fb.data(), m.opt.width, m.opt.height, m.image.rgba.data()); break;
    case 4: downsample<4>(m.fb.data(), m.opt.width, m.opt.height, m.image.rgba.data()); break;
    default: throw std::logic_error("Renderer: supersample out of range");  // validated
  }

  m.drawOverlayText(ov);  // at output resolution, over its panels
  return m.image;
}

Overlay Renderer::Impl::layoutOverlay(const Scene& s, const CameraView& view) {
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

void Renderer::Impl::drawOverlayPanels(const Overlay& ov) {
  const float ss = static_cast<float>(opt.supersample);
  const auto panel = palette::toRgba8(palette::kTextPanel);
  auto rect = [&](const int r[4], palette::Rgba8 c) {
    batch.rect(r[0] * ss, r[1] * ss, r[2] * ss, r[3] * ss, c);
  };
  rect(ov.title_panel, panel);
  if (!ov.scale_bar) return;
  rect(ov.bar_panel, panel);
  const auto c = palette::toRgba8(palette::kScaleBar);
  const float x0 = ov.bar_x0 * ss, x1 = ov.bar_x1 * ss;
  const float bottom = ov.bar_bottom * ss, top = (ov.bar_bottom - ov.bar_thickness) * ss;
  const float tick_top = ov.tick_top * ss;
  const float tick_w = std::max(1.0f, 0.5f * ov.bar_thickness) * ss;
  batch.rect(x0, top, x1, bottom, c);                    // the bar
  batch.rect(x0, tick_top, x0 + tick_w, bottom, c);      // end ticks
  batch.rect(x1 - tick_w, tick_top, x1, bottom, c);
}

void Renderer::Impl::drawOverlayText(const Overlay& ov) {
  font.draw(image, ov.title_x, ov.title_baseline, ov.title, palette::kText);
  if (ov.scale_bar) font.draw(image, ov.label_x, ov.label_baseline, ov.bar_label, palette::kText);
}

}  // namespace formsim::render
