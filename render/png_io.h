// PNG files with libpng. Written bytes depend only on the pixels: a fixed zlib
// level and filter, and no time or software chunks, so frames compare bit for bit.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "render/image.h"

namespace scout::render {

struct PngSettings {
  int zlib_level = 1;  // 0..9; 1 is several times faster than 6 for some 10 % more bytes
  // When set, looked at every 64 rows: once true the encoding is abandoned (a large
  // frame takes about a second, and Ctrl-C must not wait for it).
  const std::atomic<bool>* abandon = nullptr;
};

// Encodes into `out` (reused between frames to avoid reallocations); false when
// abandoned, with `out` incomplete.
bool encode_png(const Image& image, const PngSettings& settings, std::vector<unsigned char>& out);

// Writes the bytes to `path`; throws Error naming the path when it cannot.
void write_file(const std::string& path, const std::vector<unsigned char>& bytes);

void write_png(const std::string& path, const Image& image, const PngSettings& settings = {});

// Reads an 8-bit RGB or RGBA PNG (alpha dropped); throws Error naming the path.
Image read_png(const std::string& path);

}  // namespace scout::render
