#include "api/render/frame_picture.hpp"

#include "engine/geometry/bed_profile.hpp"
#include "engine/geometry/polygon.hpp"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "api/json/case_json.hpp"
#include "api/render/bitmap_font.hpp"
#include "api/render/gif_animation.hpp"
#include "engine/scene/case_config.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::api {

using nlohmann::json;

namespace {

constexpr Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrey{128, 128, 128};

const json& frame_fields(const json& result, std::size_t k) {
  if (!result.contains("frames") || k >= result["frames"].size()) throw std::invalid_argument("no frame " + std::to_string(k));
  const json& f = result["frames"][k]["fields"];
  if (!f.contains("x") || !f.contains("y")) throw std::invalid_argument("the frame needs fields x and y");
  return f;
}

// A column of a frame; null (a value the JSON could not hold, e.g. from a diverging run) reads NaN.
std::vector<double> numbers(const json& column) {
  std::vector<double> out;
  if (!column.is_array()) return out;
  out.reserve(column.size());
  for (const auto& v : column) out.push_back(v.is_number() ? v.get<double>() : NAN);
  return out;
}

std::vector<double> field_values(const json& f, const std::string& field) {
  if (field == "speed") {
    if (!f.contains("vx") || !f.contains("vy")) throw std::invalid_argument("speed needs fields vx and vy");
    const auto vx = numbers(f["vx"]), vy = numbers(f["vy"]);
    std::vector<double> speed;
    for (std::size_t i = 0; i < vx.size() && i < vy.size(); ++i) speed.push_back(std::hypot(vx[i], vy[i]));
    return speed;
  }
  if (field != "p" && field != "rho" && field != "vx" && field != "vy") throw std::invalid_argument("cannot colour by '" + field + "' (p, rho, speed, vx, vy)");
  if (!f.contains(field)) throw std::invalid_argument("the frame has no field '" + field + "'");
  return numbers(f[field]);
}

double highest(const json& f) {
  double top = 0;
  for (double y : numbers(f["y"]))
    if (std::isfinite(y)) top = std::max(top, y);
  return top;
}

std::string number(double v, const char* format = "%.3g") {
  return printf_string(format, std::abs(v) < 1e-12 ? 0.0 : v);
}

// A tick spacing of 1, 2 or 5 times a power of ten giving at most about `ticks` intervals.
double tick_step(double span, int ticks) {
  const double raw = span / ticks, decade = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

void draw_axes(Image& img, const FrameLayout& l, const TankView& view) {
  const int s = l.text_scale;
  const double step = tick_step(view.length, 8);
  for (double x = 0; x <= view.length + 1e-9; x += step) {
    const auto [px, py] = l.pixel(x, 0);
    for (int d = 1; d <= 3 * s; ++d) img.set(px, l.top + l.plot_height + d, kBlack);
    const std::string label = number(x);
    draw_text(img, std::clamp(px - text_width(label, s) / 2, 0, img.width - text_width(label, s)), l.top + l.plot_height + 5 * s, label, kBlack, s);
  }
  const std::string x_unit = "x [m]";
  const double y_step = tick_step(l.shown_height, 8);  // a tall narrow tank needs its own
  draw_text(img, l.left + l.plot_width - text_width(x_unit, s), l.top + l.plot_height + 14 * s, x_unit, kBlack, s);
  for (double y = 0; y <= l.shown_height + 1e-9; y += y_step) {
    const auto [px, py] = l.pixel(0, y);
    for (int d = 1; d <= 3 * s; ++d) img.set(l.left - d, py, kBlack);
    const std::string label = number(y);
    draw_text(img, l.left - 5 * s - text_width(label, s), std::max(0, py - 3 * s), label, kBlack, s);
  }
  draw_text(img, 2 * s, 3 * s, "y [m]", kBlack, s);
}

void draw_colour_bar(Image& img, const FrameLayout& l, const ColourScale& scale) {
  const int s = l.text_scale, x0 = l.bar_left, w = l.bar_width;
  for (int r = 0; r < l.plot_height; ++r) {
    const Rgb c = level_colour(1.0 - static_cast<double>(r) / std::max(1, l.plot_height - 1));
    for (int x = x0; x < x0 + w; ++x) img.set(x, l.top + r, c);
  }
  for (int r = -1; r <= l.plot_height; ++r) img.set(x0 - 1, l.top + r, kBlack), img.set(x0 + w, l.top + r, kBlack);
  for (int x = x0 - 1; x <= x0 + w; ++x) img.set(x, l.top - 1, kBlack), img.set(x, l.top + l.plot_height, kBlack);
  for (int k = 0; k <= 2; ++k) {
    const double v = scale.lo + (scale.hi - scale.lo) * k / 2.0;
    const int row = l.top + l.plot_height - 1 - (l.plot_height - 1) * k / 2;
    draw_text(img, x0 + w + 4 * s, std::clamp(row - 3 * s, 0, img.height - text_height(s)), number(v, "%.4g"), kBlack, s);
  }
}

// The bed (grey below its profile) and the polygon obstacles (grey inside, by the even-odd rule
// at each pixel's centre).
void draw_shapes(Image& img, const FrameLayout& l, const TankView& view) {
  if (view.bed.empty() && view.outlines.empty()) return;
  const BedProfile bed(view.bed);
  const double m = 1.0 / l.pixels_per_metre;
  for (int row = 0; row < l.plot_height; ++row) {
    const double y = (l.plot_height - 1 - row + 0.5) * m;
    for (int col = 0; col < l.plot_width; ++col) {
      const double x = (col + 0.5) * m;
      const bool solid = y < bed.height(x) ||
                         std::any_of(view.outlines.begin(), view.outlines.end(), [&](const std::vector<Point>& o) { return contains(o, {x, y}); });
      if (solid) img.set(l.left + col, l.top + row, kGrey);
    }
  }
}

}  // namespace

TankView view_of_case(const json& c) {
  const CaseConfig cfg = parse_case(c);
  TankView v{cfg.tank.length, cfg.tank.height, cfg.resolution.dx, {}, {}, {}, cfg.tank.bed};
  for (const auto& o : cfg.obstacles) {
    if (o.polygon()) {
      v.outlines.push_back(o.outline);
      continue;
    }
    double y = 0;
    for (const auto& slot : o.slots) {
      v.solids.push_back({o.x_min, y, o.x_min + o.width, slot.y_min});
      y = slot.y_max;
    }
    v.solids.push_back({o.x_min, y, o.x_min + o.width, o.height});
  }
  const double g = cfg.physics.gravity, H = highest_water_level(cfg), rho0 = cfg.physics.rho0;
  const double b = rho0 * std::pow(sound_speed(cfg), 2) / cfg.physics.gamma;  // Tait's B (paper eq. 11)
  v.scales = {rho0 * g * H, 2 * std::sqrt(g * H), rho0, rho0 * std::pow(1 + rho0 * g * H / b, 1 / cfg.physics.gamma)};
  return v;
}

std::pair<int, int> FrameLayout::pixel(double x, double y) const {
  return {left + static_cast<int>(std::floor(x * pixels_per_metre)), top + plot_height - 1 - static_cast<int>(std::floor(y * pixels_per_metre))};
}

FrameLayout frame_layout(const TankView& view, double top_y, int plot_width) {
  if (plot_width < 100 || plot_width > 4000) throw std::invalid_argument("width must be 100 to 4000 pixels");
  FrameLayout l;
  l.text_scale = plot_width >= 720 ? 2 : 1;
  const int s = l.text_scale;
  l.shown_height = std::min(view.height, std::max(1.2 * top_y, 0.5 * view.length));
  l.pixels_per_metre = plot_width / view.length;
  l.plot_width = plot_width;
  const double plot_height = std::ceil(l.shown_height * l.pixels_per_metre);
  if (!(plot_height <= kMaxPictureSide))
    throw PictureTooLarge("the tank drawn " + std::to_string(plot_width) + " pixels across would be " + number(plot_height, "%.0f") +
                          " tall (at most " + std::to_string(kMaxPictureSide) + "): ask for a smaller width");
  l.plot_height = std::max(1, static_cast<int>(plot_height));
  l.left = text_width("0.00", s) + 10 * s, l.top = 14 * s;
  l.bar_left = l.left + plot_width + 12 * s, l.bar_width = 10 * s;
  l.width = l.bar_left + l.bar_width + 4 * s + text_width("-0.0000e+00", s) + 4 * s;
  l.height = l.top + l.plot_height + 24 * s;
  return l;
}

// The rectangular solids, grey.
template <class InTank>
void draw_solids(Image& img, const FrameLayout& l, const TankView& view, const InTank& in_tank) {
  for (const auto& b : view.solids) {
    const auto [x0, y1] = l.pixel(b[0], b[1]);
    const auto [x1, y0] = l.pixel(b[2], b[3]);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x < x1; ++x)
        if (in_tank(x, y)) img.set(x, y, kGrey);
  }
}

Image frame_image(const json& result, std::size_t k, const FrameStyle& style, const TankView& view, const FrameLayout& l) {
  const json& f = frame_fields(result, k);
  const auto xs = numbers(f["x"]), ys = numbers(f["y"]);
  const std::vector<double> values = field_values(f, style.field);
  const ColourScale scale = colour_scale(style.field, style.scale, view.scales, values);
  Image img(l.width, l.height, kWhite);
  auto in_tank = [&](int x, int y) { return x >= l.left && x < l.left + l.plot_width && y >= l.top && y < l.top + l.plot_height; };
  const int radius = std::max(1, static_cast<int>(std::lround(0.5 * view.dx * l.pixels_per_metre)));
  // A 3D frame with z is a side view from z < 0: the particles farthest across drawn first, the
  // nearest last, over the obstacles (which stand somewhere across the width).
  const bool side_view = f.contains("z");
  std::vector<std::size_t> order(xs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (side_view) {
    const auto zs = numbers(f["z"]);
    if (zs.size() == xs.size()) std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return zs[a] > zs[b]; });
    draw_solids(img, l, view, in_tank);
  }
  for (const std::size_t i : order) {
    if (i >= ys.size() || i >= values.size()) continue;
    // Outside the tank (or not a number): not drawn, and never cast to a pixel index.
    if (!(xs[i] >= 0 && xs[i] <= view.length && ys[i] >= 0 && ys[i] <= l.shown_height) || !std::isfinite(values[i])) continue;
    const Rgb c = level_colour(scale.position(values[i]));
    const auto [cx, cy] = l.pixel(xs[i], ys[i]);
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
        if (dx * dx + dy * dy <= radius * radius && in_tank(cx + dx, cy + dy)) img.set(cx + dx, cy + dy, c);
  }
  if (!side_view) draw_solids(img, l, view, in_tank);
  draw_shapes(img, l, view);
  for (int x = l.left - 1; x <= l.left + l.plot_width; ++x) img.set(x, l.top + l.plot_height, kBlack);  // the floor
  for (int y = l.top; y <= l.top + l.plot_height; ++y) img.set(l.left - 1, y, kBlack), img.set(l.left + l.plot_width, y, kBlack);  // the walls
  draw_axes(img, l, view);
  draw_colour_bar(img, l, scale);
  const std::string title = "t = " + number(result["frames"][k].value("t", 0.0), "%.3f") + " s   " + (side_view ? "side view   " : "") + scale.label +
                            (style.scale == ScaleMode::Percentile ? " (2-98 percentile)" : "");
  draw_text(img, l.left + std::max(0, (l.plot_width - text_width(title, l.text_scale)) / 2), 3 * l.text_scale, title, kBlack, l.text_scale);
  return img;
}

std::string frame_png(const json& result, std::size_t k, const FrameStyle& style, const TankView& view) {
  return encode_png(frame_image(result, k, style, view, picture_layout(result, k, style, view)));
}

double highest_particle(const json& result) {
  const std::size_t n = result.contains("frames") ? result["frames"].size() : 0;
  if (n == 0) throw std::invalid_argument("the result has no frames");
  double top = 0;
  for (std::size_t k = 0; k < n; ++k) top = std::max(top, highest(frame_fields(result, k)));
  return top;
}

double highest_particle(const json& result, std::size_t k) { return highest(frame_fields(result, k)); }

FrameLayout animation_layout(const json& result, const FrameStyle& style, const TankView& view) {
  return frame_layout(view, highest_particle(result), style.width);
}

FrameLayout picture_layout(const json& result, std::size_t k, const FrameStyle& style, const TankView& view) {
  return frame_layout(view, highest(frame_fields(result, k)), style.width);
}

std::string animation_gif(const json& result, const FrameStyle& style, const TankView& view, int delay_centiseconds) {
  const FrameLayout layout = animation_layout(result, style, view);
  const std::size_t n = result["frames"].size();
  GifWriter gif(layout.width, layout.height, delay_centiseconds);
  for (std::size_t k = 0; k < n; ++k) gif.add(frame_image(result, k, style, view, layout));
  return gif.finish();
}

}  // namespace dambreak::api
