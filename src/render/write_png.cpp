#include "render/write_png.hpp"

#include <png.h>

#include <cstring>

#include "util/errors.hpp"

namespace meshlog {

std::string encode_png(const Image& image) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  // The first call asks for the size, the second writes.
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), 0, nullptr))
    throw fatal(std::string("cannot encode a PNG: ") + png.message);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, image.rgb.data(), 0, nullptr))
    throw fatal(std::string("cannot encode a PNG: ") + png.message);
  out.resize(size);
  return out;
}

}  // namespace meshlog
