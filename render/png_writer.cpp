#include "render/png_writer.hpp"

#include "render/fast_png.hpp"

#include <fcntl.h>
#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

namespace formsim::render {

namespace {

// libpng reports errors through a callback that must not return; throwing a C++
// exception through libpng's C frames is what its own C++ users do, but longjmp is the
// documented way, so the writer uses setjmp and keeps the message here.
struct PngError {
  char message[256] = "unknown libpng error";
};

[[noreturn]] void onPngError(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  if (err != nullptr) std::snprintf(err->message, sizeof err->message, "%s", msg);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // warnings are not errors

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

bool allOpaque(const Image& img) {
  const std::size_t n = img.rgba.size();
  for (std::size_t i = 3; i < n; i += 4)
    if (img.rgba[i] != 255) return false;
  return true;
}

// Encodes into an open file; returns an empty string on success, else the reason.
// Kept free of C++ objects with destructors between setjmp and the libpng calls.
std::string encode(std::FILE* f, const Image& img, int level, const png_bytep* rows) {
  PngError err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, onPngWarning);
  if (png == nullptr) return "libpng could not allocate a writer";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "libpng could not allocate a writer";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return err.message;
  }
  png_init_io(png, f);
  const bool opaque = allOpaque(img);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width),
               static_cast<png_uint_32>(img.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // No row filter: on rendered frames (flat colour, thin anti-aliased shapes) filter NONE
  // gave both the smallest files and the fastest encodes in a comparison of NONE, SUB, UP,
  // PAETH and adaptive filtering at zlib levels 1-3 with the default, RLE and FILTERED
  // strategies (adaptive filtering costs ~2×; 84 % of the time is deflate itself).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);  // drop the A byte of RGBA rows
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace

namespace {

// `path`: how messages name the file.
void writeIn(int dir_fd, const std::string& name, const std::string& path, const Image& img, const PngOptions& options) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4) {
    throw std::invalid_argument("png " + path + ": image is empty or its rgba size does "
                                "not match " + std::to_string(img.width) + "x" +
                                std::to_string(img.height) + "x4");
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    throw std::invalid_argument("png: compression_level must be in [0, 9]");
  }
  if (name.empty() || name.find('/') != std::string::npos) {
    throw std::invalid_argument("png: not a file name: '" + name + "'");
  }
  // A fresh temporary file with an unpredictable name (O_EXCL | O_NOFOLLOW: nothing planted
  // in the folder is followed or reused), renamed over `name` when whole.
  std::string tmp;
  int fd = -1;
  {
    static thread_local std::random_device device;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
      tmp = "." + name + "." + std::to_string(device()) + ".tmp";
      fd = ::openat(dir_fd, tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
      if (fd < 0 && errno != EEXIST) break;
    }
  }
  if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  std::vector<char> buffer;  // the stream's buffer: declared first, so it outlives the FILE
  std::unique_ptr<std::FILE, FileCloser> f(::fdopen(fd, "wb"));
  if (!f) {
    const int e = errno;
    ::close(fd);
    ::unlinkat(dir_fd, tmp.c_str(), 0);
    throw std::runtime_error("cannot create " + path + ": " + std::strerror(e));
  }
  std::string reason;
  // The whole file in memory (reused per thread: no allocation per frame), one write.
  thread_local std::vector<std::uint8_t> file;
  if (options.fast && fastpng::encodeRgb(img, file)) {
    std::setvbuf(f.get(), nullptr, _IONBF, 0);
    if (std::fwrite(file.data(), 1, file.size(), f.get()) != file.size()) reason = std::strerror(errno);
  } else {
    buffer.resize(1 << 18);
    std::setvbuf(f.get(), buffer.data(), _IOFBF, buffer.size());
    std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
    for (int r = 0; r < img.height; ++r)
      rows[static_cast<std::size_t>(r)] = const_cast<png_bytep>(img.rgba.data() + img.offset(0, r));
    reason = encode(f.get(), img, options.compression_level, rows.data());
  }
  if (reason.empty() && std::fflush(f.get()) != 0) reason = std::strerror(errno);
  if (reason.empty() && std::ferror(f.get())) reason = "write error";
  const int close_rc = std::fclose(f.release());
  if (reason.empty() && close_rc != 0) reason = std::strerror(errno);
  if (reason.empty() && ::renameat(dir_fd, tmp.c_str(), dir_fd, name.c_str()) != 0)
    reason = std::string("cannot rename ") + tmp + ": " + std::strerror(errno);
  if (!reason.empty()) {
    ::unlinkat(dir_fd, tmp.c_str(), 0);
    throw std::runtime_error("cannot write " + path + ": " + reason);
  }
}

}  // namespace

void writePngAt(int dir_fd, const std::string& name, const Image& img, const PngOptions& options) {
  writeIn(dir_fd, name, name, img, options);
}

void writePng(const std::string& path, const Image& img, const PngOptions& options) {
  const std::filesystem::path p(path);
  const std::string folder = p.has_parent_path() ? p.parent_path().string() : std::string(".");
  const int dir_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{dir_fd};
  writeIn(dir_fd, p.filename().string(), path, img, options);
}

Image readPng(const std::string& path) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) {
    const std::string reason = pi.message;
    png_image_free(&pi);
    throw std::runtime_error("readPng: cannot read " + path + ": " + reason);
  }
  pi.format = PNG_FORMAT_RGBA;
  Image img;
  img.width = static_cast<int>(pi.width);
  img.height = static_cast<int>(pi.height);
  img.rgba.resize(PNG_IMAGE_SIZE(pi));
  if (!png_image_finish_read(&pi, nullptr, img.rgba.data(), 0, nullptr)) {
    const std::string reason = pi.message;
    png_image_free(&pi);
    throw std::runtime_error("readPng: cannot decode " + path + ": " + reason);
  }
  return img;
}

}  // namespace formsim::render
