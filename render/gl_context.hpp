#pragma once
// An OpenGL context without a window, made by one back end: OSMesa (osmesa_module.cpp) or
// EGL without a surface (egl_module.cpp). The renderer draws into framebuffer objects of
// its own, so the context needs no default framebuffer of any size. Internal to render/.

namespace formsim::render {

class GlContext {
 public:
  virtual ~GlContext() = default;  ///< releases and destroys the context
  /// Makes the context current on the calling thread; false if the GL library refuses.
  virtual bool makeCurrent() = 0;
  /// Called when a frame (or the set-up) is done on this thread, so that the next call may
  /// come from another thread: EGL refuses a context that is current elsewhere, OSMesa
  /// does not mind (no-op).
  virtual void doneCurrent() {}
  /// "osmesa" or "egl", for messages.
  virtual const char* name() const = 0;
};

}  // namespace formsim::render
