#include "render/gl_module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "render/frame_renderer.hpp"

// Set by render/CMakeLists.txt: the modules' directory relative to the installed program's
// and to the built program's directory, and the installed one as an absolute path.
#ifndef FORMSIM_GL_MODULE_RELDIR_INSTALL
#error "FORMSIM_GL_MODULE_RELDIR_INSTALL must be defined by the build"
#endif

namespace formsim::render {
namespace {

std::vector<std::filesystem::path> searchDirs() {
  if (const char* env = std::getenv("FORMSIM_GL_MODULE_DIR"); env != nullptr && *env != '\0') return {env};
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path() / FORMSIM_GL_MODULE_RELDIR_INSTALL);
    dirs.push_back(exe.parent_path() / FORMSIM_GL_MODULE_RELDIR_BUILD);
  }
  dirs.emplace_back(FORMSIM_GL_MODULE_DIR_INSTALL);
  return dirs;
}

const GlModuleEntry& load(GlBackend backend) {
  const std::string file = glModuleFileName(backend);
  std::string tried;
  for (const std::filesystem::path& dir : searchDirs()) {
    const std::filesystem::path path = (dir / file).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += "\n  " + path.string() + ": not there";
      continue;
    }
    // RTLD_LOCAL: each module's GL library stays its own (OSMesa and libOpenGL export the
    // same gl* names). Never closed: Mesa keeps threads and state that outlive contexts.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      tried += "\n  " + path.string() + ": " + (why != nullptr ? why : "cannot be loaded");
      continue;
    }
    using EntryFn = const GlModuleEntry* (*)();
    auto entry_fn = reinterpret_cast<EntryFn>(::dlsym(handle, FORMSIM_GL_MODULE_ENTRY_NAME));
    const GlModuleEntry* entry = entry_fn != nullptr ? entry_fn() : nullptr;
    if (entry == nullptr || entry->abi != kGlModuleAbi || entry->options_size != sizeof(RenderOptions) ||
        entry->scene_size != sizeof(Scene) || entry->image_size != sizeof(Image) || entry->create == nullptr) {
      tried += "\n  " + path.string() + ": not a module of this formsim build";
      continue;
    }
    return *entry;
  }
  throw GlModuleError(std::string("cannot load the ") + glBackendName(backend) +
                      " renderer module, which frames and video need; looked for " + file + " in:" + tried +
                      "\n  (reinstall formsim, or set FORMSIM_GL_MODULE_DIR to the folder that holds it)");
}

}  // namespace

std::string glModuleFileName(GlBackend backend) {
  return std::string("libformsim-gl-") + glBackendName(backend) + ".so";
}

const GlModuleEntry& loadGlModule(GlBackend backend) {
  // A loaded module is kept; after a failure the next call looks again.
  static std::mutex mutex;
  static std::array<const GlModuleEntry*, 2> loaded{};
  const std::lock_guard lock(mutex);
  const GlModuleEntry*& slot = loaded[backend == GlBackend::OSMesa ? 0 : 1];
  if (slot == nullptr) slot = &load(backend);
  return *slot;
}

}  // namespace formsim::render
