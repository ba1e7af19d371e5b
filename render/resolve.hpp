#pragma once
// From the supersampled framebuffer to the output picture: box filter, then composite
// over the background.

#include <cstdint>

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

}  // namespace formsim::render
