#pragma once
// Particle pictures from a run's own result JSON: one frame as PNG, or every frame as an animated
// GIF. Particles are dots over the tank, coloured on a fixed physical scale by default; each
// picture carries axes in metres, the time, a colour bar with units, and the tank's walls and
// obstacles.
#include <array>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "api/render/colour_scale.hpp"
#include "api/render/png_image.hpp"
#include "engine/geometry/point.hpp"

namespace dambreak::api {

struct TankView {
  double length, height, dx;  // the tank drawn, and the particle spacing (dot size)
  std::vector<std::array<double, 4>> solids;  // obstacle parts (x_min, y_min, x_max, y_max), drawn grey
  PhysicalScales scales;                      // the fixed colour scales
  std::vector<std::vector<Point>> outlines;   // polygon obstacles, drawn grey
  std::vector<Point> bed;                     // the floor's profile (empty: flat), grey below it
};
// The view of a case JSON's tank, bed and obstacles (slots cut out). Throws CaseError for an invalid case.
TankView view_of_case(const nlohmann::json& case_json);

struct FrameStyle {
  std::string field = "p";  // p, rho, speed (from vx and vy), vx, vy
  ScaleMode scale = ScaleMode::Fixed;
  int width = 960;  // pixels across the tank; the picture adds margins for the axes and the colour bar
};

// Where the tank lands in a picture; one layout serves every frame of an animation.
struct FrameLayout {
  int text_scale = 1;  // font pixels are text_scale x text_scale
  int left = 0, top = 0, plot_width = 0, plot_height = 0;  // the tank's rectangle
  int width = 0, height = 0;                               // the whole picture
  int bar_left = 0, bar_width = 0;                         // the colour bar, beside the tank, as tall
  double pixels_per_metre = 1, shown_height = 0;           // tall tanks are cropped above the water
  std::pair<int, int> pixel(double x, double y) const;     // column and row of a point of the tank
};
// A picture whose tank would be drawn taller than kMaxPictureSide pixels (a tall, narrow tank at a
// large width): the caller asks for a smaller width.
constexpr int kMaxPictureSide = 20000;
struct PictureTooLarge : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};
// The layout for particles no higher than `highest`: the view up to 1.2 x that, at least half the
// tank's length, at most its height. Throws PictureTooLarge, or std::invalid_argument for a width
// outside [100, 4000].
FrameLayout frame_layout(const TankView& view, double highest, int plot_width);
// Frame k's own layout (the PNG's), and the highest particle of any frame (the animation's crop;
// throws std::invalid_argument if there is no frame).
FrameLayout picture_layout(const nlohmann::json& result, std::size_t k, const FrameStyle& style, const TankView& view);
double highest_particle(const nlohmann::json& result);
double highest_particle(const nlohmann::json& result, std::size_t k);  // in frame k

// Frame k drawn in `layout`. Throws std::invalid_argument if there is no frame k or it lacks x, y
// or the field.
Image frame_image(const nlohmann::json& result, std::size_t k, const FrameStyle& style, const TankView& view, const FrameLayout& layout);
std::string frame_png(const nlohmann::json& result, std::size_t k, const FrameStyle& style, const TankView& view);
// The one layout every frame of an animation shares: cropped to the highest particle of any frame.
// Throws std::invalid_argument if the result has no frames.
FrameLayout animation_layout(const nlohmann::json& result, const FrameStyle& style, const TankView& view);
// Every frame in one layout, `delay` hundredths of a second apart, looping. Throws
// std::invalid_argument if the result has no frames (or a frame lacks what the style needs).
std::string animation_gif(const nlohmann::json& result, const FrameStyle& style, const TankView& view, int delay_centiseconds = 10);

}  // namespace dambreak::api
