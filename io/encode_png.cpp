#include "io/encode_png.hpp"

#include <png.h>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"

namespace mlslice {

namespace {

void write_to_stream(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
}

void flush_stream(png_structp png) { static_cast<std::ostream*>(png_get_io_ptr(png))->flush(); }

}  // namespace

void encode_png(std::ostream& out, const std::vector<std::uint8_t>& pixels, int width, int height,
                const std::string& what, PngColour colour) {
  const std::size_t channels = colour == PngColour::Rgba ? 4 : 1;
  if (width <= 0 || height <= 0 || pixels.size() != static_cast<std::size_t>(width) * height * channels)
    throw InputError(what + ": " + std::to_string(pixels.size()) + " bytes do not make a " + std::to_string(width) +
                     " x " + std::to_string(height) + " image");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw InputError(what + ": cannot start the PNG encoder");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw InputError(what + ": the PNG encoder failed");
  }
  png_set_write_fn(png, &out, write_to_stream, flush_stream);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               colour == PngColour::Rgba ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // No row filters, as PrusaSlicer writes its layers: readers decode them with inflate
  // alone, and layer images (long runs of 0 and 255) compress as well without.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  for (int row = 0; row < height; ++row)
    png_write_row(png, const_cast<png_bytep>(pixels.data() + static_cast<std::size_t>(row) * width * channels));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

void write_png(const std::string& path, const std::vector<std::uint8_t>& pixels, int width, int height,
               PngColour colour) {
  AtomicFile file(path);
  encode_png(file.stream(), pixels, width, height, path, colour);
  file.commit();
}

}  // namespace mlslice
