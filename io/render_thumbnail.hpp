#pragma once
// A preview image of the sliced part for printer screens and print hosts (G-code
// thumbnails, the resin archive's thumbnail/ entries): the part seen from the front and
// above, every layer's cross-section drawn as a slab top, bottom layer first, coloured by
// height (dark low, light high), on a transparent background.
#include <cstdint>
#include <vector>

#include "core/slicer.hpp"

namespace mlslice {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width × height × 4, top row first, straight alpha
};

// The camera looks along +y, tilted down by this angle (degrees): low enough that walls
// show, high enough that tops do. Painting layers bottom first is exact for any tilt in
// (0°, 90°): a point hidden behind another on screen always lies lower and farther back.
constexpr double kThumbnailTiltDeg = 35.0;

// `width` × `height` RGBA pixels (row-major, top row first, straight alpha), the part
// scaled to fit with a margin of 4 % a side and centred. Layers with no contour are
// skipped; no layer at all gives a transparent image.
std::vector<std::uint8_t> render_thumbnail(const std::vector<Layer>& layers, int width, int height);

}  // namespace mlslice
