// Pictures are well formed and show what they should: the PNG decodes (libpng) to the tank's
// aspect with particles in the colours of their field; the SVG is balanced XML with one series
// per curve and one point per sample.
#include <gtest/gtest.h>

#include <regex>

#include "api/render/pictures.hpp"
#include "api/render/png_image.hpp"
#include "api/result_json.hpp"
#include "engine/sim/simulation.hpp"
#include "test_cases.hpp"

namespace dambreak {
namespace {

using nlohmann::json;

json paper_result() {
  const CaseConfig c = test::preset_case("paper-obstacle-solid", {{"resolution.dx", "0.02"}, {"time.end", "0.3"}, {"outputs.frames.times", "[0.0, 0.25]"}});
  Simulation sim(c);
  json r = api::result_json(sim.run(), c.resolution.dx);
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
  const api::Image img = api::decode_png(api::frame_png(r, 0, "p", view, 600));
  EXPECT_EQ(img.width, 600);
  EXPECT_EQ(img.height, 300);  // cropped to half the length: the water is 0.5 m high in a 1.2 m tank
  int coloured = 0, grey = 0, red = 0, blue = 0;
  for (const api::Rgb& p : img.pixels) {
    if (p.r == 128 && p.g == 128 && p.b == 128) ++grey;
    else if (!(p.r == 255 && p.g == 255 && p.b == 255) && !(p.r == 0 && p.g == 0 && p.b == 0)) ++coloured;
    red += p.r > 200 && p.g < 80 && p.b < 80;
    blue += p.b > 200 && p.r < 80 && p.g < 80;
  }
  // At t = 0 the column covers 0.4 x 0.5 m of the 1.2 x 0.6 m view: about 28 % of the pixels.
  EXPECT_NEAR(coloured / static_cast<double>(img.pixels.size()), 0.4 * 0.5 / (1.2 * 0.6), 0.06);
  EXPECT_GT(grey, 0);  // the obstacle
  EXPECT_GT(red, 0);   // high pressure at the bottom
  EXPECT_GT(blue, 0);  // zero at the surface
  EXPECT_THROW(api::frame_png(r, 0, "temperature", view), std::invalid_argument);
  EXPECT_THROW(api::frame_png(r, 9, "p", view), std::invalid_argument);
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
