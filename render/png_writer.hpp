#pragma once
// PNG files of rendered frames (libdeflate for opaque frames, else libpng), and reading them back.

#include <string>

#include "render/frame_sink.hpp"
#include "render/image.hpp"

namespace formsim::render {

/// PNG encoding settings. The defaults favour speed (frames of a long run) over size.
struct PngOptions {
  /// zlib level 0..9 (0 = store, 9 = smallest, slowest), used when `fast` is false or the
  /// image has translucent pixels. 2 is as fast as 1 on rendered frames and 6 % smaller;
  /// 3 is ~10 % slower for 8 % less; 0 is ~6× faster but writes the raw 2.7 MB.
  int compression_level = 2;
  /// Opaque images compressed with libdeflate at its level 1 inside a minimal PNG container
  /// (render/fast_png.hpp). Measured at 1280×720 on saved frames, compression alone, same
  /// session: the 1,000-robot bench frames 6.1 ms and 162 KB per frame against zlib level 2's
  /// 8.3 ms and 171 KB; the obstacle passage's frames 3.3 ms and 78 KB against 6.0 ms and
  /// 87 KB. false: libpng and zlib at compression_level, filter NONE.
  bool fast = true;
};

/// Writes img as an 8-bit PNG: colour type RGB when every pixel is opaque (alpha 255, as
/// every Renderer frame is), RGBA otherwise; readPng gives back the same RGBA pixels.
/// The bytes are a function of the pixels and the options only.
/// The file appears atomically (written to "<path>.tmp", then renamed).
/// Throws std::invalid_argument for an image whose rgba size does not match
/// width × height × 4 or that is empty, std::runtime_error with the path and the reason
/// when the file cannot be written.
void writePng(const std::string& path, const Image& img, const PngOptions& options = {});

/// The same, as the file `name` (no '/') in the open folder `dir_fd`: written under an
/// unpredictable temporary name created with O_EXCL | O_NOFOLLOW, then renamed (renameat) over
/// `name`, so a symbolic link planted in the folder is replaced, never followed.
void writePngAt(int dir_fd, const std::string& name, const Image& img, const PngOptions& options = {});

/// Reads any PNG (any bit depth, palette, grey or colour, with or without alpha) as 8-bit
/// RGBA, row 0 at the top; opaque images get alpha 255. Throws std::runtime_error with
/// the path and the reason.
Image readPng(const std::string& path);

}  // namespace formsim::render
