// The EGL GL module (libformsim-gl-egl.so): the renderer in an EGL context without any
// surface, on Mesa's software device (llvmpipe, the rasterizer OSMesa uses too), through
// the EGL device platform (EGL_EXT_platform_device, EGL_MESA_device_software) and
// EGL_KHR_surfaceless_context. No display, window system or GPU is needed or used: the
// software device is chosen even where a GPU is present, so the frames do not depend on
// the machine's graphics hardware. The GL functions come from libOpenGL (glvnd), which
// dispatches to the current EGL context.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_renderer.hpp"

namespace formsim::render {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

[[noreturn]] void fail(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  throw std::runtime_error("OpenGL (egl): " + what + " (EGL error " + code +
                           "; Mesa's EGL and llvmpipe: Debian packages libegl-mesa0 and libgl1-mesa-dri)");
}

template <class F>
F proc(const char* name) {
  auto f = reinterpret_cast<F>(eglGetProcAddress(name));
  if (f == nullptr) fail(std::string("no ") + name);
  return f;
}

// The display of Mesa's software device, initialized (EGL shares it in the process).
EGLDisplay softwareDisplay() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  for (const char* ext : {"EGL_EXT_platform_base", "EGL_EXT_device_enumeration", "EGL_EXT_device_query",
                          "EGL_EXT_platform_device"}) {
    if (!hasExtension(client, ext)) fail(std::string("the EGL library lacks ") + ext);
  }
  const auto queryDevices = proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto queryDeviceString = proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  const auto getPlatformDisplay = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) fail("found no EGL device");
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (!queryDevices(count, devices.data(), &count)) fail("could not list the EGL devices");
  for (EGLint i = 0; i < count; ++i) {
    if (!hasExtension(queryDeviceString(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS),
                      "EGL_MESA_device_software"))
      continue;
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
    if (d == EGL_NO_DISPLAY) fail("could not open the software device");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) fail("could not initialize the software device");
    return d;
  }
  fail("found no software EGL device (EGL_MESA_device_software) among " + std::to_string(count));
}

class EglContext final : public GlContext {
 public:
  EglContext() : display_(softwareDisplay()) {
    if (!hasExtension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
      fail("the software device lacks EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("desktop OpenGL is not available");
    // Any configuration that renders desktop GL: nothing is drawn into its surfaces.
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(display_, want, &config, 1, &n) || n < 1) fail("found no desktop-OpenGL configuration");
    // A compatibility context, like OSMesa's: the renderer uses client-side vertex arrays
    // and the fixed-function matrices.
    const EGLint attributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                 EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) fail("could not create a context");
  }
  ~EglContext() override {
    doneCurrent();
    eglDestroyContext(display_, context_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  bool makeCurrent() override {
    // The current context is kept per thread and client API; this thread may never have
    // bound desktop GL (EGL's default is OpenGL ES).
    if (!eglBindAPI(EGL_OPENGL_API)) return false;
    return eglGetCurrentContext() == context_ ||  // (doneCurrent was not called after the last use)
           eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }
  void doneCurrent() override {
    if (eglBindAPI(EGL_OPENGL_API) && eglGetCurrentContext() == context_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  const char* name() const override { return "egl"; }

 private:
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace
}  // namespace formsim::render

extern "C" __attribute__((visibility("default"))) const formsim::render::GlModuleEntry* FORMSIM_GL_MODULE_ENTRY() {
  return formsim::render::glModuleEntry<formsim::render::EglContext>("egl");
}
