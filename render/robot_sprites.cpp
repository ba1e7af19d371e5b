#include "render/robot_sprites.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace formsim::render {

namespace {

enum Attribute : GLuint { kPos = 0, kLocal, kHandle, kShape, kFill, kOutline, kMark };

const char* const kVertexShader = R"(#version 130
in vec2 a_pos;
in vec2 a_local;
in vec4 a_handle;
in vec2 a_shape;
in vec4 a_fill;
in vec4 a_outline;
in vec4 a_mark;
out vec2 v_local;
flat out vec4 v_handle;
flat out vec2 v_shape;
flat out vec4 v_fill;
flat out vec4 v_outline;
flat out vec4 v_mark;
void main() {
  gl_Position = gl_ModelViewProjectionMatrix * vec4(a_pos, 0.0, 1.0);
  v_local = a_local;
  v_handle = a_handle;
  v_shape = a_shape;
  v_fill = a_fill;
  v_outline = a_outline;
  v_mark = a_mark;
}
)";

// Layers of the glyph, later ones on top: chassis fill and rim, wheels, heading wedge,
// handle dot with its ring. Fragments outside every layer are discarded.
const char* const kFragmentShaderTemplate = R"(#version 130
in vec2 v_local;
flat in vec4 v_handle;   // handle u, v, dot radius, ring width [radii]
flat in vec2 v_shape;    // rim width, wheel half width [radii]
flat in vec4 v_fill;
flat in vec4 v_outline;
flat in vec4 v_mark;
uniform vec4 u_wheel;
uniform vec4 u_dot;
void main() {
  vec2 p = v_local;
  float d = length(p);
  vec4 c = vec4(0.0);
  bool any = false;
  if (d <= 1.0) { c = (d >= 1.0 - v_shape.x) ? v_outline : v_fill; any = true; }
  if (abs(p.x) <= WHEEL_HALF_LENGTH && abs(abs(p.y) - 1.0) <= v_shape.y) { c = u_wheel; any = true; }
  if (p.x >= WEDGE_START && p.x <= WEDGE_TIP &&
      abs(p.y) <= WEDGE_HALF_WIDTH * (WEDGE_TIP - p.x) / (WEDGE_TIP - WEDGE_START)) {
    c = v_mark; any = true;
  }
  float dh = length(p - v_handle.xy);
  if (dh <= v_handle.z + v_handle.w) { c = (dh <= v_handle.z) ? u_dot : v_mark; any = true; }
  if (!any) discard;
  gl_FragColor = c;
}
)";

std::string fragmentSource() {
  std::string s = kFragmentShaderTemplate;
  auto def = [](const char* name, float v) {
    return std::string("#define ") + name + " " + std::to_string(v) + "\n";
  };
  const std::string defs = def("WHEEL_HALF_LENGTH", robot_glyph::kWheelHalfLength) +
                           def("WEDGE_START", robot_glyph::kWedgeStart) +
                           def("WEDGE_TIP", robot_glyph::kWedgeTip) +
                           def("WEDGE_HALF_WIDTH", robot_glyph::kWedgeHalfWidth);
  const auto eol = s.find('\n');  // after #version
  s.insert(eol + 1, defs);
  return s;
}

GLuint compile(GLenum type, const std::string& src) {
  const GLuint sh = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(sh, sizeof log, nullptr, log);
    glDeleteShader(sh);
    throw std::runtime_error(std::string("render: the robot shader does not compile: ") + log);
  }
  return sh;
}

}  // namespace

RobotSprites::RobotSprites() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragmentSource());
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glBindAttribLocation(program_, kPos, "a_pos");  // location 0: provokes the vertex
  glBindAttribLocation(program_, kLocal, "a_local");
  glBindAttribLocation(program_, kHandle, "a_handle");
  glBindAttribLocation(program_, kShape, "a_shape");
  glBindAttribLocation(program_, kFill, "a_fill");
  glBindAttribLocation(program_, kOutline, "a_outline");
  glBindAttribLocation(program_, kMark, "a_mark");
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    glDeleteProgram(program_);
    throw std::runtime_error(std::string("render: the robot shader program does not link: ") + log);
  }
  u_wheel_ = glGetUniformLocation(program_, "u_wheel");
  u_dot_ = glGetUniformLocation(program_, "u_dot");
}

RobotSprites::~RobotSprites() {
  if (program_ != 0) glDeleteProgram(program_);
}

void RobotSprites::clear() {
  vertices_.clear();
  indices_.clear();
}

void RobotSprites::add(const RobotSprite& r) {
  const float R = r.radius;
  const float inv = 1.0f / R;
  // Heading and left axes on screen (y down flips the world's sin).
  const float ux = std::cos(r.theta), uy = -std::sin(r.theta);
  const float lx = uy, ly = -ux;
  // Handle in the robot frame [radii].
  const float dx = r.handle.x - r.center.x, dy = r.handle.y - r.center.y;
  const float hu = (dx * ux + dy * uy) * inv, hv = (dx * lx + dy * ly) * inv;
  const float hr = r.handle_radius * inv, hring = r.handle_ring * inv;
  const float ww = r.wheel_half_width * inv;
  // Half sizes of the quad along the heading and across it [radii]: the disk, the wheels
  // (which stick out sideways only: they are shorter than the radius along the heading)
  // and the handle dot, which may lie outside the disk. Fragments are llvmpipe's cost
  // here, so the quad is kept tight.
  const float hd = hr + hring;
  const float eu = std::max({1.0f, robot_glyph::kWheelHalfLength, std::fabs(hu) + hd}) + 0.01f;
  const float ev = std::max(1.0f + ww, std::fabs(hv) + hd) + 0.01f;
  const auto base = static_cast<std::uint32_t>(vertices_.size());
  const float su[4] = {-eu, eu, eu, -eu}, sv[4] = {-ev, -ev, ev, ev};
  for (int k = 0; k < 4; ++k) {
    Vertex v;
    v.x = r.center.x + R * (su[k] * ux + sv[k] * lx);
    v.y = r.center.y + R * (su[k] * uy + sv[k] * ly);
    v.u = su[k];
    v.v = sv[k];
    v.hu = hu;
    v.hv = hv;
    v.hr = hr;
    v.hring = hring;
    v.ow = r.outline_width * inv;
    v.ww = ww;
    std::copy(r.fill.begin(), r.fill.end(), v.fill);
    std::copy(r.outline.begin(), r.outline.end(), v.outline);
    std::copy(r.mark.begin(), r.mark.end(), v.mark);
    vertices_.push_back(v);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices_.push_back(base + i);
}

void RobotSprites::draw(palette::Rgba8 wheel, palette::Rgba8 handle_dot) {
  if (vertices_.empty()) return;
  glUseProgram(program_);
  glUniform4f(u_wheel_, wheel[0] / 255.0f, wheel[1] / 255.0f, wheel[2] / 255.0f, wheel[3] / 255.0f);
  glUniform4f(u_dot_, handle_dot[0] / 255.0f, handle_dot[1] / 255.0f, handle_dot[2] / 255.0f,
              handle_dot[3] / 255.0f);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  const auto* base = reinterpret_cast<const char*>(vertices_.data());
  auto attrib = [&](GLuint loc, GLint n, GLenum type, GLboolean norm, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, type, norm, stride, base + offset);
  };
  attrib(kPos, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, x));
  attrib(kLocal, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, u));
  attrib(kHandle, 4, GL_FLOAT, GL_FALSE, offsetof(Vertex, hu));
  attrib(kShape, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, ow));
  attrib(kFill, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, fill));
  attrib(kOutline, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, outline));
  attrib(kMark, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, mark));
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_.size()), GL_UNSIGNED_INT,
                 indices_.data());
  for (GLuint loc = kPos; loc <= kMark; ++loc) glDisableVertexAttribArray(loc);
  glUseProgram(0);
}

}  // namespace formsim::render
