#include "api/render/png_image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace dambreak::api {

namespace {
void append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}
void no_flush(png_structp) {}
[[noreturn]] void fail(png_structp, png_const_charp message) { throw std::runtime_error(std::string("png: ") + message); }

struct Reader {
  const std::string& bytes;
  std::size_t at = 0;
};
void read_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->at + length > r->bytes.size()) png_error(png, "truncated");
  std::memcpy(data, r->bytes.data() + r->at, length);
  r->at += length;
}
}  // namespace

std::string encode_png(const Image& image) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, fail, nullptr);
  png_infop info = png_create_info_struct(png);
  try {
    png_set_write_fn(png, &out, append, no_flush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, reinterpret_cast<png_const_bytep>(&image.pixels[static_cast<std::size_t>(y) * image.width]));
    png_write_end(png, nullptr);
  } catch (...) {
    png_destroy_write_struct(&png, &info);
    throw;
  }
  png_destroy_write_struct(&png, &info);
  return out;
}

Image decode_png(const std::string& bytes) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, fail, nullptr);
  png_infop info = png_create_info_struct(png);
  Reader reader{bytes};
  try {
    png_set_read_fn(png, &reader, read_bytes);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    const int w = static_cast<int>(png_get_image_width(png, info)), h = static_cast<int>(png_get_image_height(png, info));
    Image image(w, h, {0, 0, 0});
    for (int y = 0; y < h; ++y) png_read_row(png, reinterpret_cast<png_bytep>(&image.pixels[static_cast<std::size_t>(y) * w]), nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return image;
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
}

Rgb colour_map(double v) {
  v = std::clamp(v, 0.0, 1.0);
  auto channel = [&](double centre) { return static_cast<std::uint8_t>(255 * std::clamp(1.5 - std::abs(4 * v - centre), 0.0, 1.0)); };
  return {channel(3), channel(2), channel(1)};
}

Rgb level_colour(double v) {
  const double level = std::round(std::clamp(v, 0.0, 1.0) * (kColourLevels - 1));
  return colour_map(level / (kColourLevels - 1));
}

}  // namespace dambreak::api
