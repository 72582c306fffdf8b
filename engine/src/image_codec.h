// Raster images in and out, through Debian's header-only stb (stb_image, stb_image_write), so
// the native and the wasm builds decode and encode the same bytes. Internal to the engine: the
// loader decodes textures with it, the exports encode the colour map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "popcard/status.h"

namespace popcard::detail {

/// The image type the first bytes say, for messages: "PNG", "JPEG", "KTX2", "WebP", "GIF",
/// "BMP", "DDS", "TIFF", or "an unknown type" (TGA has no signature and lands there).
const char* imageFormatName(const uint8_t* bytes, size_t size);

struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  ///< 4 bytes per pixel, row 0 first
};

/// Decodes a PNG or JPEG to RGBA8. UnsupportedFeature naming the type for any other image;
/// TooLarge when width x height exceeds maxTexels; ParseError for a damaged PNG or JPEG.
Result<Rgba8Image> decodePngOrJpeg(const uint8_t* bytes, size_t size, size_t maxTexels);

/// A PNG (RGB8, no interlace) of `rgb` (3 bytes per pixel, rows top first).
std::vector<uint8_t> encodePng(const uint8_t* rgb, int width, int height);

/// A baseline JPEG (RGB, quality 1..100) of `rgb`.
std::vector<uint8_t> encodeJpeg(const uint8_t* rgb, int width, int height, int quality);

/// A zlib stream (RFC 1950, as PDF's FlateDecode reads it) of `data`.
std::vector<uint8_t> deflateZlib(const uint8_t* data, size_t size);

}  // namespace popcard::detail
