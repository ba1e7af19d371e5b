#pragma once
// From the supersampled framebuffer to the output picture: box filter, then composite
// over the background.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace formsim::render {

/// fb: (ss·W) × (ss·H) RGBA pixels, row 0 at the top, with premultiplied alpha (what
/// blending with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA for colour and GL_ONE,
/// GL_ONE_MINUS_SRC_ALPHA for alpha leaves when drawing onto transparent black).
/// background: opaque W × H. out: resized to W × H, opaque.
/// Each output pixel averages its ss × ss block (C, A), rounding to nearest, then
/// out = C + round((255 − A) · BG / 255): an opaque block gives exactly its colour, an
/// empty block exactly the background. ss in 1..4. ss = 2 has an SSE2 path with results
/// identical to the scalar code.
void resolveOver(const std::uint8_t* fb, int ss, const Image& background, Image& out);

/// Output pixels [x0, x1) × [y0, y1), row 0 at the top.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Where framebuffer pixel (x, y) (x right, y down in the picture) of a part of a
/// framebuffer lies in memory: data points at pixel (x0, y0), one row down is `stride`
/// bytes further (negative for a buffer stored bottom row first, as glReadPixels fills it).
struct FramebufferView {
  const std::uint8_t* data = nullptr;
  std::ptrdiff_t stride = 0;
  int x0 = 0, y0 = 0;
  const std::uint8_t* at(int x, int y) const {
    return data + static_cast<std::ptrdiff_t>(y - y0) * stride + static_cast<std::ptrdiff_t>(x - x0) * 4;
  }
};

/// The same, where only the pixels inside `regions` (clipped to the picture; they may
/// overlap) come from the framebuffer, and every other pixel is the background's: fb is
/// read only inside the regions (their ss× pixels must be in it). Inside the regions the
/// bytes are those of the full resolveOver.
void resolveOver(const FramebufferView& fb, int ss, const Image& background, Image& out,
                 const std::vector<PixelRect>& regions);

/// The same inside the regions, and out's other pixels are left as they are (out must
/// already have the background's size; std::invalid_argument otherwise).
void resolveRegions(const FramebufferView& fb, int ss, const Image& background, Image& out,
                    const std::vector<PixelRect>& regions);

}  // namespace formsim::render
