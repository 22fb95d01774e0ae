#include "api/render/gif_animation.hpp"

#include <gif_lib.h>

#include <cstring>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace dambreak::api {

namespace {

std::uint32_t key(Rgb c) { return (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b; }

// White first (the background), then black and greys for lines, solids and text, then the levels.
std::vector<Rgb> palette() {
  std::vector<Rgb> p = {{255, 255, 255}, {0, 0, 0}, {128, 128, 128}, {64, 64, 64}};
  for (int k = 0; k < kColourLevels; ++k) p.push_back(level_colour(static_cast<double>(k) / (kColourLevels - 1)));
  return p;
}

int write_bytes(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
  return length;
}

[[noreturn]] void fail(const char* what, int error) { throw std::runtime_error(std::string("gif: ") + what + ": " + GifErrorString(error)); }

}  // namespace

struct GifWriter::State {
  std::string bytes;
  GifFileType* gif = nullptr;  // closed by ~State, also when the writer's constructor throws
  ~State() {
    if (gif) {
      int error = 0;
      EGifCloseFile(gif, &error);
    }
  }
  int width, height, delay;
  std::vector<Rgb> colours = palette();
  std::unordered_map<std::uint32_t, GifPixelType> index;  // exact colours, and the nearest entry of others once met
  std::vector<GifPixelType> row;

  GifPixelType lookup(Rgb c) {
    if (auto it = index.find(key(c)); it != index.end()) return it->second;
    std::size_t best = 0;
    long best_d = -1;
    for (std::size_t k = 0; k < colours.size(); ++k) {
      const long dr = c.r - colours[k].r, dg = c.g - colours[k].g, db = c.b - colours[k].b, d = dr * dr + dg * dg + db * db;
      if (best_d < 0 || d < best_d) best = k, best_d = d;
    }
    return index[key(c)] = static_cast<GifPixelType>(best);
  }
};

GifWriter::GifWriter(int width, int height, int delay_centiseconds) : state_(std::make_unique<State>()) {
  State& s = *state_;
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535) throw std::invalid_argument("gif: frame size out of range");
  s.width = width, s.height = height, s.delay = delay_centiseconds, s.row.resize(static_cast<std::size_t>(width));
  for (std::size_t k = s.colours.size(); k-- > 0;) s.index[key(s.colours[k])] = static_cast<GifPixelType>(k);  // first entry wins
  int error = 0;
  s.gif = EGifOpen(&s.bytes, write_bytes, &error);
  if (!s.gif) fail("open", error);
  EGifSetGifVersion(s.gif, true);  // GIF89a: delays and the loop need extensions
  std::vector<GifColorType> map(256, GifColorType{0, 0, 0});
  for (std::size_t k = 0; k < s.colours.size() && k < map.size(); ++k) map[k] = {s.colours[k].r, s.colours[k].g, s.colours[k].b};
  ColorMapObject* colour_map = GifMakeMapObject(256, map.data());
  const int put = EGifPutScreenDesc(s.gif, width, height, 8, 0, colour_map);
  GifFreeMapObject(colour_map);
  if (put == GIF_ERROR) fail("screen", s.gif->Error);
  // NETSCAPE2.0 application extension: loop count 0, for ever.
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(s.gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR || EGifPutExtensionBlock(s.gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(s.gif, 3, loop) == GIF_ERROR || EGifPutExtensionTrailer(s.gif) == GIF_ERROR)
    fail("loop extension", s.gif->Error);
}

GifWriter::~GifWriter() = default;

void GifWriter::add(const Image& frame) {
  State& s = *state_;
  if (!s.gif) throw std::logic_error("gif: frame added after finish()");
  if (frame.width != s.width || frame.height != s.height)
    throw std::invalid_argument("gif: a " + std::to_string(frame.width) + " x " + std::to_string(frame.height) + " frame in a " +
                                std::to_string(s.width) + " x " + std::to_string(s.height) + " animation");
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = s.delay;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const auto length = EGifGCBToExtension(&gcb, ext);
  if (EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), ext) == GIF_ERROR) fail("frame delay", s.gif->Error);
  if (EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, nullptr) == GIF_ERROR) fail("image", s.gif->Error);
  for (int y = 0; y < s.height; ++y) {
    const Rgb* line = &frame.pixels[static_cast<std::size_t>(y) * s.width];
    for (int x = 0; x < s.width; ++x) s.row[static_cast<std::size_t>(x)] = s.lookup(line[x]);
    if (EGifPutLine(s.gif, s.row.data(), s.width) == GIF_ERROR) fail("line", s.gif->Error);
  }
}

std::string GifWriter::finish() {
  State& s = *state_;
  if (!s.gif) throw std::logic_error("gif: finish() called twice");
  int error = 0;
  const int closed = EGifCloseFile(s.gif, &error);
  s.gif = nullptr;
  if (closed == GIF_ERROR) fail("close", error);
  return std::move(s.bytes);
}

namespace {
struct Reader {
  const std::string& bytes;
  std::size_t at = 0;
};
int read_bytes(GifFileType* gif, GifByteType* out, int length) {
  auto* r = static_cast<Reader*>(gif->UserData);
  const std::size_t n = std::min(static_cast<std::size_t>(length), r->bytes.size() - r->at);
  std::memcpy(out, r->bytes.data() + r->at, n);
  r->at += n;
  return static_cast<int>(n);
}
bool has_loop(const ExtensionBlock* blocks, int count) {
  for (int e = 0; e < count; ++e)
    if (blocks[e].Function == APPLICATION_EXT_FUNC_CODE && blocks[e].ByteCount == 11 && std::memcmp(blocks[e].Bytes, "NETSCAPE2.0", 11) == 0) return true;
  return false;
}
}  // namespace

DecodedGif decode_gif(const std::string& bytes) {
  Reader reader{bytes};
  int error = 0;
  GifFileType* gif = DGifOpen(&reader, read_bytes, &error);
  if (!gif) fail("open", error);
  struct Closer {
    GifFileType* g;
    ~Closer() {
      int e = 0;
      DGifCloseFile(g, &e);
    }
  } closer{gif};
  if (DGifSlurp(gif) == GIF_ERROR) fail("read", gif->Error);
  DecodedGif out;
  out.width = gif->SWidth, out.height = gif->SHeight;
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& im = gif->SavedImages[i];
    const ColorMapObject* map = im.ImageDesc.ColorMap ? im.ImageDesc.ColorMap : gif->SColorMap;
    if (!map) throw std::runtime_error("gif: frame " + std::to_string(i) + " has no colour map");
    Image frame(out.width, out.height, {255, 255, 255});
    for (int y = 0; y < im.ImageDesc.Height; ++y)
      for (int x = 0; x < im.ImageDesc.Width; ++x) {
        const int k = im.RasterBits[static_cast<std::size_t>(y) * im.ImageDesc.Width + x];
        if (k >= map->ColorCount) throw std::runtime_error("gif: colour index out of the map");
        const GifColorType c = map->Colors[k];
        frame.set(im.ImageDesc.Left + x, im.ImageDesc.Top + y, {c.Red, c.Green, c.Blue});
      }
    GraphicsControlBlock gcb{};
    out.delays_centiseconds.push_back(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK ? gcb.DelayTime : 0);
    out.loops = out.loops || has_loop(im.ExtensionBlocks, im.ExtensionBlockCount);
    out.frames.push_back(std::move(frame));
  }
  out.loops = out.loops || has_loop(gif->ExtensionBlocks, gif->ExtensionBlockCount);
  return out;
}

}  // namespace dambreak::api
