#pragma once
// An 8-bit RGBA picture in memory.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace formsim::render {

/// width × height pixels, 4 bytes each (R, G, B, A; A = 255 is opaque), rows stored
/// top to bottom: row 0 is the TOP of the picture, as in PNG files and video frames.
struct Image {
  int width = 0;   ///< [pixels], >= 0
  int height = 0;  ///< [pixels], >= 0
  std::vector<std::uint8_t> rgba;  ///< size 4 · width · height

  /// Byte offset of pixel (col, row) in rgba.
  std::size_t offset(int col, int row) const {
    return (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(col)) * 4u;
  }
};

}  // namespace formsim::render
