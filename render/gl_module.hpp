#pragma once
// Finding and loading a GL module: the shared library that holds the renderer's OpenGL
// code for one back end (libformsim-gl-osmesa.so, libformsim-gl-egl.so) and links the GL
// libraries (OSMesa and LLVM, or EGL). The formsim program links none of them; Renderer
// loads its back end's module on first use, once per process (modules stay loaded).
//
// Where a module is looked for, first found wins:
//   1. $FORMSIM_GL_MODULE_DIR, when set (and then only there);
//   2. next to the program, where `cmake --install` puts it: <dir of the running
//      executable>/<relative path from the install's bin/ to lib/formsim/>;
//   3. the same for the build tree (build/tools/formsim finds build/lib/formsim/ or wherever
//      the build put the modules);
//   4. the install's lib/formsim/ as an absolute path (programs of your own that link
//      formsim::render and live elsewhere).

#include <stdexcept>
#include <string>

#include "render/renderer.hpp"

namespace formsim::render {

struct GlModuleEntry;

/// The module of a back end cannot be found, loaded or used; what() says where it was
/// looked for and why each failed.
class GlModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// File name of the back end's module (no directory).
std::string glModuleFileName(GlBackend backend);

/// The back end's module, loaded on the first call (thread-safe). Throws GlModuleError.
const GlModuleEntry& loadGlModule(GlBackend backend);

}  // namespace formsim::render
