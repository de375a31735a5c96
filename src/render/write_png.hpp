// write_png: an Image as PNG bytes, with libpng.
#pragma once

#include <string>

#include "render/rasterize.hpp"

namespace meshlog {

// The image as an 8-bit RGB PNG. Throws FatalError when libpng fails.
std::string encode_png(const Image& image);

}  // namespace meshlog
