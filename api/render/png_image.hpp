#pragma once
// RGB images encoded as PNG with libpng (Debian's libpng-dev).
#include <cstdint>
#include <string>
#include <vector>

namespace dambreak::api {

struct Rgb {
  std::uint8_t r, g, b;
};

struct Image {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major, top row first
  Image(int w, int h, Rgb fill) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  void set(int x, int y, Rgb c) {
    if (x >= 0 && y >= 0 && x < width && y < height) pixels[static_cast<std::size_t>(y) * width + x] = c;
  }
};

std::string encode_png(const Image& image);  // the PNG file's bytes
// Decodes a PNG (any libpng-readable colour type) to RGB; throws std::runtime_error on bad data.
Image decode_png(const std::string& bytes);

// Colour map from blue (0) through green to red (1): the "jet"-like map SPH plots use.
Rgb colour_map(double value01);
// The map at one of kColourLevels evenly spaced levels (values beyond 0..1 take the ends): what
// particle pictures draw, so that a 256-colour GIF holds every colour of a frame exactly.
constexpr int kColourLevels = 252;
Rgb level_colour(double value01);

}  // namespace dambreak::api
