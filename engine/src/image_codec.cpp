// stb's implementations live in this one translation unit. Only the PNG and JPEG decoders are
// built: glTF 2.0 allows no other image type without an extension, and every decoder left out
// is code an untrusted file cannot reach.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wcast-qual"
#if defined(__clang__)
#pragma GCC diagnostic ignored "-Wunknown-warning-option"
#pragma GCC diagnostic ignored "-Wshorten-64-to-32"
#pragma GCC diagnostic ignored "-Wcomma"
#endif
#endif
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#define STBI_WRITE_NO_STDIO
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <cstring>
#include <limits>
#include <string>

#include "image_codec.h"

namespace popcard::detail {

namespace {

bool startsWith(const uint8_t* bytes, size_t size, const char* magic, size_t length, size_t at = 0) {
  return size >= at + length && std::memcmp(bytes + at, magic, length) == 0;
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

const char* imageFormatName(const uint8_t* bytes, size_t size) {
  if (startsWith(bytes, size, "\x89PNG\r\n\x1a\n", 8)) return "PNG";
  if (startsWith(bytes, size, "\xff\xd8\xff", 3)) return "JPEG";
  if (startsWith(bytes, size, "\xabKTX 20\xbb", 8)) return "KTX2";
  if (startsWith(bytes, size, "RIFF", 4) && startsWith(bytes, size, "WEBP", 4, 8)) return "WebP";
  if (startsWith(bytes, size, "GIF8", 4)) return "GIF";
  if (startsWith(bytes, size, "BM", 2)) return "BMP";
  if (startsWith(bytes, size, "DDS ", 4)) return "DDS";
  if (startsWith(bytes, size, "II*\0", 4) || startsWith(bytes, size, "MM\0*", 4)) return "TIFF";
  return "an unknown type";
}

Result<Rgba8Image> decodePngOrJpeg(const uint8_t* bytes, size_t size, size_t maxTexels) {
  const std::string format = imageFormatName(bytes, size);
  if (format != "PNG" && format != "JPEG")
    return Status(ErrorCode::UnsupportedFeature, "the image is " + format + "; only PNG and JPEG are decoded");
  if (size > size_t(std::numeric_limits<int>::max()))
    return Status(ErrorCode::TooLarge, "the " + format + " image is over 2 GB");
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels))
    return Status(ErrorCode::ParseError, "the " + format + " image cannot be read (" + stbi_failure_reason() + ")");
  if (uint64_t(width) * uint64_t(height) > maxTexels)
    return Status(ErrorCode::TooLarge, "the " + format + " image has " + std::to_string(width) + " x " +
                                           std::to_string(height) + " pixels, over the limit of " +
                                           std::to_string(maxTexels));
  stbi_uc* pixels = stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4);
  if (!pixels)
    return Status(ErrorCode::ParseError, "the " + format + " image cannot be decoded (" + stbi_failure_reason() + ")");
  Rgba8Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels, pixels + size_t(width) * size_t(height) * 4);
  stbi_image_free(pixels);
  return image;
}

std::vector<uint8_t> encodePng(const uint8_t* rgb, int width, int height) {
  std::vector<uint8_t> out;
  stbi_write_png_to_func(&appendBytes, &out, width, height, 3, rgb, width * 3);
  return out;
}

std::vector<uint8_t> encodeJpeg(const uint8_t* rgb, int width, int height, int quality) {
  std::vector<uint8_t> out;
  stbi_write_jpg_to_func(&appendBytes, &out, width, height, 3, rgb, quality);
  return out;
}

std::vector<uint8_t> deflateZlib(const uint8_t* data, size_t size) {
  int length = 0;
  unsigned char* compressed = stbi_zlib_compress(const_cast<unsigned char*>(data), int(size), &length, 8);
  std::vector<uint8_t> out(compressed, compressed + length);
  STBIW_FREE(compressed);
  return out;
}

}  // namespace popcard::detail
