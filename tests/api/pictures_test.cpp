// Pictures are well formed and show what they should: the PNG decodes (libpng) to the tank's
// aspect with particles in the colours of their field; the SVG is balanced XML with one series
// per curve and one point per sample.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <tuple>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "api/render/bitmap_font.hpp"
#include "api/render/frame_picture.hpp"
#include "api/render/gif_animation.hpp"
#include "api/render/pictures.hpp"
#include "api/render/png_image.hpp"
#include "api/json/result_json.hpp"
#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

using nlohmann::json;

json paper_result() {
  const CaseConfig c = test::preset_case("paper-obstacle-solid", {{"resolution.dx", "0.02"}, {"time.end", "0.3"}, {"outputs.frames.times", "[0.0, 0.25]"}});
  Simulation sim(c);
  json r = api::result_json(sim.run());
  r["case"] = api::case_to_json(c);
  return r;
}

// Tags open and close in order (a light well-formedness check for the SVG we write).
bool balanced(const std::string& svg) {
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([a-z]+)[^>]*?(/?)>)");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    if (m[3] == "/") continue;  // self-closing
    if (m[1] == "/") {
      if (stack.empty() || stack.back() != m[2]) return false;
      stack.pop_back();
    } else {
      stack.push_back(m[2]);
    }
  }
  return stack.empty();
}

TEST(Pictures, FramePngShowsTheParticles) {
  const json r = paper_result();
  const api::TankView view = api::view_of_case(r["case"]);
  const api::Image img = api::decode_png(api::frame_png(r, 0, {"p", api::ScaleMode::Fixed, 600}, view));
  const api::FrameLayout l = api::frame_layout(view, 0.5, 600);
  EXPECT_EQ(img.width, l.width);
  EXPECT_EQ(img.height, l.height);
  EXPECT_EQ(l.plot_width, 600);
  EXPECT_EQ(l.plot_height, 300);  // cropped to half the length: the water is 0.5 m high in a 1.2 m tank
  int coloured = 0, grey = 0, red = 0, blue = 0;
  for (int y = l.top; y < l.top + l.plot_height; ++y)
    for (int x = l.left; x < l.left + l.plot_width; ++x) {
      const api::Rgb p = img.pixels[static_cast<std::size_t>(y) * img.width + x];
      if (p.r == 128 && p.g == 128 && p.b == 128) ++grey;
      else if (!(p.r == 255 && p.g == 255 && p.b == 255) && !(p.r == 0 && p.g == 0 && p.b == 0)) ++coloured;
      red += p.r > 200 && p.g < 80 && p.b < 80;
      blue += p.b > 200 && p.r < 80 && p.g < 80;
    }
  // At t = 0 the column covers 0.4 x 0.5 m of the 1.2 x 0.6 m view: about 28 % of the tank's pixels.
  EXPECT_NEAR(coloured / static_cast<double>(l.plot_width * l.plot_height), 0.4 * 0.5 / (1.2 * 0.6), 0.06);
  EXPECT_GT(grey, 0);  // the obstacle
  EXPECT_GT(red, 0);   // rho g H at the bottom
  EXPECT_GT(blue, 0);  // zero at the surface
  EXPECT_THROW(api::frame_png(r, 0, {"temperature"}, view), std::invalid_argument);
  EXPECT_THROW(api::frame_png(r, 9, {"p"}, view), std::invalid_argument);
  EXPECT_THROW(api::scale_mode("log"), std::invalid_argument);
}

// One frame of three particles whose places and pressures are known: each lands on the pixel the
// layout gives, in the colour its pressure has on the scale; the colour bar runs blue to red.
TEST(Pictures, ParticlesLandOnTheirPixelInTheirColour) {
  json c = api::preset("paper-obstacle-solid");
  api::set_by_dotted_path(c, "resolution.dx", 0.02);
  json r{{"case", api::case_to_json(api::parse_and_validate_case(c))}};
  const api::TankView view = api::view_of_case(r["case"]);
  const double rgh = 1000 * 9.81 * 0.5;  // the preset's water is 0.5 m deep
  EXPECT_NEAR(view.scales.rho_g_h, rgh, 1e-9);
  EXPECT_NEAR(view.scales.wave_speed, 2 * std::sqrt(9.81 * 0.5), 1e-12);
  const std::vector<double> xs{0.3, 0.9, 1.1}, ys{0.1, 0.2, 0.05}, ps{0.5 * rgh, rgh, 2 * rgh};
  r["frames"] = json::array({{{"t", 0.25}, {"particles", 3}, {"fields", {{"x", xs}, {"y", ys}, {"p", ps}}}}});
  for (const api::ScaleMode mode : {api::ScaleMode::Fixed, api::ScaleMode::Percentile}) {
    const api::Image img = api::decode_png(api::frame_png(r, 0, {"p", mode, 600}, view));
    const api::FrameLayout l = api::frame_layout(view, 0.2, 600);
    ASSERT_EQ(img.width, l.width);
    const api::ColourScale scale = api::colour_scale("p", mode, view.scales, ps);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const auto [px, py] = l.pixel(xs[i], ys[i]);
      const api::Rgb got = img.pixels[static_cast<std::size_t>(py) * img.width + px], want = api::level_colour(scale.position(ps[i]));
      EXPECT_EQ(std::tie(got.r, got.g, got.b), std::tie(want.r, want.g, want.b)) << "particle " << i;
    }
    if (mode == api::ScaleMode::Fixed) {
      const api::Rgb half = api::level_colour(0.5), red = api::level_colour(1.0);
      const auto [px, py] = l.pixel(xs[0], ys[0]);
      const api::Rgb got = img.pixels[static_cast<std::size_t>(py) * img.width + px];
      EXPECT_EQ(std::tie(got.r, got.g, got.b), std::tie(half.r, half.g, half.b));  // half of rho g H: the middle colour
      const auto [qx, qy] = l.pixel(xs[2], ys[2]);
      const api::Rgb over = img.pixels[static_cast<std::size_t>(qy) * img.width + qx];
      EXPECT_EQ(std::tie(over.r, over.g, over.b), std::tie(red.r, red.g, red.b));  // twice it saturates at red
    } else {
      EXPECT_NEAR(scale.lo, 0.5 * rgh + 0.04 * 0.5 * rgh, 1e-6);  // the 2nd percentile of three values
    }
    const int bar_x = l.bar_left + l.bar_width / 2;
    const api::Rgb top = img.pixels[static_cast<std::size_t>(l.top) * img.width + bar_x];
    const api::Rgb bottom = img.pixels[static_cast<std::size_t>(l.top + l.plot_height - 1) * img.width + bar_x];
    const api::Rgb red = api::level_colour(1), blue = api::level_colour(0);
    EXPECT_EQ(std::tie(top.r, top.g, top.b), std::tie(red.r, red.g, red.b));
    EXPECT_EQ(std::tie(bottom.r, bottom.g, bottom.b), std::tie(blue.r, blue.g, blue.b));
  }
}

// The labels are drawn: the title (time and unit) differs between frames at different times, and
// the tick labels under the floor are dark pixels in the bottom margin.
TEST(Pictures, FramesCarryTheirTimeAndAxes) {
  const json r = paper_result();
  const api::TankView view = api::view_of_case(r["case"]);
  const api::FrameLayout l = api::frame_layout(view, 0.5, 600);
  const api::Image a = api::frame_image(r, 0, {"p"}, view, l), b = api::frame_image(r, 1, {"p"}, view, l);
  auto dark_in = [](const api::Image& img, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < img.width; ++x) n += img.pixels[static_cast<std::size_t>(y) * img.width + x].r < 60;
    return n;
  };
  EXPECT_GT(dark_in(a, 0, l.top - 1), 50);                                  // the title
  EXPECT_GT(dark_in(a, l.top + l.plot_height + 2, l.height), 50);           // tick labels and "x [m]"
  int differ = 0;
  for (int y = 0; y < l.top - 1; ++y)
    for (int x = 0; x < a.width; ++x) differ += a.pixels[static_cast<std::size_t>(y) * a.width + x].r != b.pixels[static_cast<std::size_t>(y) * b.width + x].r;
  EXPECT_GT(differ, 0);  // "t = 0.000 s" against "t = 0.250 s"
  api::Image glyph(5, 7, {255, 255, 255});
  api::draw_text(glyph, 0, 0, "1", {0, 0, 0});
  const char* one = "..#...##....#....#....#....#...###.";  // the font's "1", row by row
  for (int k = 0; k < 35; ++k) EXPECT_EQ(glyph.pixels[static_cast<std::size_t>(k)].r == 0, one[k] == '#') << "pixel " << k;
}

// Values a diverging run can leave (null in stored JSON, NaN or far outside the tank in memory) are
// not drawn and never become a pixel index; the others still are. A tall, narrow tank at a large
// width is refused with PictureTooLarge rather than drawn 200,000 pixels high.
TEST(Pictures, BadValuesAreSkippedAndHugePicturesRefused) {
  json c = api::preset("paper-obstacle-solid");
  api::set_by_dotted_path(c, "resolution.dx", 0.02);
  json r{{"case", api::case_to_json(api::parse_and_validate_case(c))}};
  const api::TankView view = api::view_of_case(r["case"]);
  r["frames"] = json::array({{{"t", 0.1}, {"particles", 4},
                              {"fields", {{"x", {0.3, nullptr, 1e300, 0.9}}, {"y", {0.1, 0.1, 0.1, 0.3}}, {"p", {100.0, 100.0, 100.0, std::nan("")}}}}}});
  const api::Image img = api::decode_png(api::frame_png(r, 0, {"p", api::ScaleMode::Percentile, 400}, view));
  const api::FrameLayout l = api::frame_layout(view, 0.3, 400);
  const auto [px, py] = l.pixel(0.3, 0.1);
  const api::Rgb drawn = img.pixels[static_cast<std::size_t>(py) * img.width + px];
  EXPECT_FALSE(drawn.r == 255 && drawn.g == 255 && drawn.b == 255);  // the good particle is there
  const auto [qx, qy] = l.pixel(0.9, 0.3);
  const api::Rgb skipped = img.pixels[static_cast<std::size_t>(qy) * img.width + qx];
  EXPECT_TRUE(skipped.r == 255 && skipped.g == 255 && skipped.b == 255);  // its pressure is NaN: not drawn
  api::TankView tall = view;
  tall.length = 0.4, tall.height = 20;
  EXPECT_THROW(api::frame_layout(tall, 20, 4000), api::PictureTooLarge);
  EXPECT_NO_THROW(api::frame_layout(tall, 20, 100));
}

// The animation: giflib reads back every frame, each equal pixel for pixel to the frame drawn
// alone in the same layout, at the delay asked, looping.
TEST(Pictures, AnimationHoldsEveryFrame) {
  const json r = paper_result();
  const api::TankView view = api::view_of_case(r["case"]);
  const api::FrameStyle style{"speed", api::ScaleMode::Fixed, 400};
  const api::DecodedGif gif = api::decode_gif(api::animation_gif(r, style, view, 20));
  ASSERT_EQ(gif.frames.size(), r["frames"].size());
  EXPECT_TRUE(gif.loops);
  const api::FrameLayout l = api::frame_layout(view, 0.5, 400);
  EXPECT_EQ(gif.width, l.width);
  EXPECT_EQ(gif.height, l.height);
  for (std::size_t k = 0; k < gif.frames.size(); ++k) {
    EXPECT_EQ(gif.delays_centiseconds[k], 20);
    const api::Image want = api::frame_image(r, k, style, view, l);
    std::size_t same = 0;
    for (std::size_t i = 0; i < want.pixels.size(); ++i)
      same += want.pixels[i].r == gif.frames[k].pixels[i].r && want.pixels[i].g == gif.frames[k].pixels[i].g && want.pixels[i].b == gif.frames[k].pixels[i].b;
    EXPECT_EQ(same, want.pixels.size()) << "frame " << k;
  }
  json none = r;
  none.erase("frames");
  EXPECT_THROW(api::animation_gif(none, style, view), std::invalid_argument);
  EXPECT_THROW(api::decode_gif("GIF89a not really"), std::runtime_error);
}

TEST(Pictures, SvgPlotsHoldTheirSeries) {
  const json r = paper_result();
  const std::string energy = api::energy_svg(r);
  EXPECT_TRUE(balanced(energy));
  const std::regex polyline("<polyline");
  EXPECT_EQ(std::distance(std::sregex_iterator(energy.begin(), energy.end(), polyline), std::sregex_iterator()), 5);
  const std::string front = api::front_svg(r);
  EXPECT_TRUE(balanced(front));
  std::smatch m;
  const std::regex points(R"(points="([^"]*)\")");
  ASSERT_TRUE(std::regex_search(front, m, points));
  std::istringstream pts(m[1].str());
  std::size_t n = 0;
  for (std::string p; pts >> p;) ++n;
  EXPECT_EQ(n, r["front"]["t"].size());
  EXPECT_TRUE(balanced(api::wall_pressure_svg(r, 0.25)));
  EXPECT_THROW(api::front_svg(json::object()), std::invalid_argument);
}

TEST(Pictures, PngRoundTrip) {
  api::Image img(7, 5, {10, 20, 30});
  img.set(3, 2, {250, 0, 0});
  const api::Image back = api::decode_png(api::encode_png(img));
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels[2 * 7 + 3].r, 250);
  EXPECT_EQ(back.pixels[0].b, 30);
  EXPECT_THROW(api::decode_png("not a png"), std::runtime_error);
}

}  // namespace
}  // namespace dambreak
