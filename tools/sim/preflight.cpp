#include "sim/preflight.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "render/gl_module.hpp"
#include "sim/video_encoder.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;

std::string reason(int err) { return std::strerror(err); }

/// The path as stat sees it; false when nothing is there (other errors throw).
bool statPath(const std::string& path, struct stat& st) {
  if (::stat(path.c_str(), &st) == 0) return true;
  if (errno == ENOENT) return false;
  throw std::runtime_error("cannot use " + path + ": " + reason(errno));
}

void requireWritableDirectory(const std::string& path, const std::string& what) {
  if (::access(path.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("cannot write in " + what + " " + path + ": " + reason(errno));
}

}  // namespace

void checkOutputSubfolder(const std::string& out_dir, const std::string& name) {
  const std::string path = out_dir + "/" + name;
  struct stat st;
  if (!statPath(path, st)) return;
  if (!S_ISDIR(st.st_mode)) throw std::runtime_error(path + " is in the way: it is a file, where formsim writes a folder");
  requireWritableDirectory(path, "the folder");
}

void checkRunEnvironment(const ScenarioSpec& spec, const std::string& out_dir) {
  if (out_dir.empty()) throw std::runtime_error("the output folder is an empty path");
  if (spec.output.video && !ffmpegAvailable())
    throw std::runtime_error("--video / output.video needs the ffmpeg program on PATH (Debian package ffmpeg); "
                             "nothing was run");
  // Frames and video need the GL back end's module (loaded on first use, render/gl_module.hpp):
  // a missing or broken module is bad input found here, not a failed run found later.
  if (spec.output.frames || spec.output.video)
    render::loadGlModule(render::parseGlBackend(spec.output.gl).value_or(render::GlBackend::OSMesa));

  struct stat st;
  if (statPath(out_dir, st)) {
    if (!S_ISDIR(st.st_mode)) throw std::runtime_error("output path " + out_dir + " is not a directory");
    requireWritableDirectory(out_dir, "output directory");
    // Files formsim replaces: a directory of that name would fail the run half-way.
    for (const char* name : {"metrics.json", "scenario.json", "trajectory.csv", "leader.csv", "series.csv", "video.mp4"}) {
      const std::string path = out_dir + "/" + name;
      struct stat inner;
      if (statPath(path, inner) && S_ISDIR(inner.st_mode))
        throw std::runtime_error(path + " is in the way: it is a folder, where formsim writes a file");
    }
    if (spec.output.frames) checkOutputSubfolder(out_dir, "frames");
    return;
  }
  // The folder will be created: its nearest existing ancestor must be a directory we may
  // write in (create_directories makes the rest).
  fs::path ancestor = fs::path(out_dir).lexically_normal();
  for (bool found = false; !found;) {
    ancestor = ancestor.has_relative_path() && ancestor.has_parent_path() ? ancestor.parent_path() : fs::path(".");
    found = statPath(ancestor.string(), st);
    if (!found && ancestor == ".")
      throw std::runtime_error("cannot create output directory " + out_dir + ": the working directory is gone");
  }
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error("cannot create output directory " + out_dir + ": " + ancestor.string() + " is not a directory");
  requireWritableDirectory(ancestor.string(), "the folder");
}

}  // namespace formsim
