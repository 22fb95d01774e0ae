#pragma once
// Text on an Image: a 5 x 7 pixel font of our own (digits, lower-case letters, a few capitals and
// signs), enough for axis ticks, units and the time. No font library for a few labels.
#include <string>

#include "api/render/png_image.hpp"

namespace dambreak::api {

// Draws `text` with its top-left corner at (x, y), each font pixel `scale` x `scale` image pixels.
// A character the font lacks is drawn as an empty box. Pixels outside the image are skipped.
void draw_text(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);
int text_width(const std::string& text, int scale = 1);  // pixels, one column of space between characters
inline int text_height(int scale = 1) { return 7 * scale; }

}  // namespace dambreak::api
