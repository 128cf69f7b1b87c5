// PNG files of rendered frames (libpng). The compression level trades file size for encoding
// time; frames are flat-coloured maps, which compress well at low levels (bench-render measures).
#pragma once

#include <string>

#include "sim/render/gl_context.h"

namespace romie::sim {

// writes `image` to `path` (whole or not at all: a temporary file renamed into place); throws
// RenderError when it cannot. Same image and level => same bytes (no time stamp is written).
void write_png(const std::string& path, const Image& image, int compression_level = 2);

// the PNG's bytes, for embedding and for tests
std::string png_bytes(const Image& image, int compression_level = 2);

// reads a PNG written by write_png (8-bit RGB); throws RenderError naming the file
Image read_png(const std::string& path);

}  // namespace romie::sim
