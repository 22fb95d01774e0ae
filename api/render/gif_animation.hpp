#pragma once
// Animated GIF through giflib (Debian's libgif-dev): one 256-colour palette for every frame (white,
// black, greys and the colour map's levels), played in a loop.
#include <memory>
#include <string>
#include <vector>

#include "api/render/png_image.hpp"

namespace dambreak::api {

// Frames added one at a time, each encoded as it comes, so an animation of many large frames never
// holds more than one picture in memory.
class GifWriter {
 public:
  GifWriter(int width, int height, int delay_centiseconds);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  // Throws std::invalid_argument for a frame of another size. A colour outside the palette takes
  // its nearest entry.
  void add(const Image& frame);
  std::string finish();  // the file's bytes; the writer takes no more frames

 private:
  struct State;
  std::unique_ptr<State> state_;
};

struct DecodedGif {
  int width = 0, height = 0;
  std::vector<Image> frames;
  std::vector<int> delays_centiseconds;
  bool loops = false;  // a NETSCAPE2.0 loop extension is present
};
// Decodes every frame (giflib's reader); throws std::runtime_error on bad data.
DecodedGif decode_gif(const std::string& bytes);

}  // namespace dambreak::api
