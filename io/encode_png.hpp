#pragma once
// PNG encoding with libpng (Debian's libpng-dev): 8-bit greyscale layer images and RGBA
// thumbnails, rows unfiltered, into a stream (for zip archives and base64 blocks) or a file.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace mlslice {

enum class PngColour { Grey, Rgba };  // 1 or 4 bytes a pixel, 8 bits a channel

// Encodes `pixels` (row-major, top row first, width × height × channels bytes); `what`
// names the image in errors (InputError).
void encode_png(std::ostream& out, const std::vector<std::uint8_t>& pixels, int width, int height,
                const std::string& what, PngColour colour = PngColour::Grey);

// The same, written atomically to `path`.
void write_png(const std::string& path, const std::vector<std::uint8_t>& pixels, int width, int height,
               PngColour colour = PngColour::Grey);

}  // namespace mlslice
