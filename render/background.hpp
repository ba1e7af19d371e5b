#pragma once
// The picture's bottom layer: background colour and the metre grid, painted on the CPU
// at output resolution. (Drawing ~80 frame-long, 2-pixel-wide grid quads in llvmpipe costs
// more than a whole 1,000-robot swarm; painting rows here costs about a millisecond and
// the result is cached while the camera does not move.)

#include "render/image.hpp"
#include "render/scene.hpp"

namespace formsim::render {

/// Grid step [m] for a zoom of meters_per_pixel (> 0): 1 m, or 10 m, 100 m, ... as needed
/// to keep lines at least 8 pixels apart. Every 10th line is a major (darker) one.
double gridStep(double meters_per_pixel);

/// Paints img (resized to width × height, opaque) with palette::kBackground and grid
/// lines one pixel wide centred on the multiples of gridStep(view) metres, anti-aliased by
/// their exact coverage of each pixel column/row (a line on a pixel border half-covers
/// the two pixels beside it). Vertical lines first, horizontal lines over them.
void paintBackground(Image& img, int width, int height, const CameraView& view);

}  // namespace formsim::render
