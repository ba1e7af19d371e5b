#pragma once
// The PNG encoder of opaque rendered frames (internal to render/, used by writePng).
//
// libpng compresses through zlib, whose deflate spends most of a frame's encode searching
// hash chains. For opaque frames writePng instead compresses the scanlines with libdeflate
// (a maintained whole-buffer DEFLATE library, level 1) and writes the few PNG chunks around
// them here: signature, IHDR (8-bit RGB), one IDAT, IEND. Measured on the bench's 1,000-robot
// frames and the passage frames: 55-75 % of zlib level 2's time with files 5-10 % smaller
// (png_writer.hpp). Filter type NONE, as libpng is asked for: on flat-colour frames it
// gave the smallest files and the fastest encodes. The output is a valid PNG that any
// decoder reads, and a pure function of the pixels.

#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace formsim::render::fastpng {

/// Sets `out` to the complete PNG file of img as 8-bit RGB and returns true when every
/// pixel is opaque (alpha 255); returns false (out unspecified) otherwise. img must be
/// non-empty with rgba.size() == 4 · width · height (std::invalid_argument otherwise).
/// Throws std::runtime_error if libdeflate cannot allocate its compressor.
bool encodeRgb(const Image& img, std::vector<std::uint8_t>& out);

}  // namespace formsim::render::fastpng
