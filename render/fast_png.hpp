#pragma once
// A fast PNG encoder for opaque rendered frames (internal to render/, used by writePng).
//
// zlib's deflate spends most of a frame's encode searching hash chains. Rendered frames
// are mostly flat colour and rows that repeat the row above, so this encoder looks for
// three matches at each position: the pixel to the left (distance 3 bytes), the pixel
// above (distance one row) and, when those are short, the last earlier place the next 4
// bytes were seen (a one-entry hash table, no chains: repeated grid lines and glyphs).
// It takes the longest (greedy) and codes the result with per-block dynamic Huffman
// codes. Filter type NONE, 8-bit RGB, one IDAT chunk. The output is a valid PNG (any
// decoder reads it) and a pure function of the pixels.

#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace formsim::render::fastpng {

/// Sets `out` to the complete PNG file of img as 8-bit RGB and returns true when every
/// pixel is opaque (alpha 255); returns false (out unspecified) otherwise. img must be
/// non-empty with rgba.size() == 4 · width · height (std::invalid_argument otherwise).
bool encodeRgb(const Image& img, std::vector<std::uint8_t>& out);

}  // namespace formsim::render::fastpng
