// A job's pictures: frames as PNG and VTK, the animation, and the plots.
// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "api/formats/vtk_frames.hpp"
#include "api/render/frame_picture.hpp"
#include "api/render/pictures.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_request.hpp"
#include "server/service/problem.hpp"

#include <cmath>

namespace dambreak::service {

using nlohmann::json;

// The frames of this job carry no positions (outputs.frames.fields without x and y): nothing to draw.
bool frames_without_positions(const httplib::Request& req, httplib::Response& res, const json& results) {
  const json& fields = results["frames"][0]["fields"];
  if (fields.contains("x") && fields.contains("y")) return false;
  send_problem(res, {404, "Not produced", "this job's frames have no x and y to draw (outputs.frames.fields)", "", "id"}, req.path);
  return true;
}

bool HttpApi::picture_too_large(const httplib::Request& req, httplib::Response& res, const api::TankView& view, const api::FrameStyle& style,
                                double top, double frames) const {
  // About 70 ns a pixel here: the limit keeps one request's drawing to tens of seconds.
  auto pixels_at = [&](int width) {
    const api::FrameLayout l = api::frame_layout(view, top, width);
    return frames * l.width * l.height;
  };
  std::string detail;
  try {
    const double pixels = pixels_at(style.width);
    if (pixels <= limits_.max_animation_pixels) return false;
    detail = approximately(frames) + (frames > 1 ? " frames make " : " frame makes ") + approximately(pixels / 1e6) +
             " M pixels; this server draws at most " + approximately(limits_.max_animation_pixels / 1e6) + " M in one request (--max-animation-pixels)";
  } catch (const api::PictureTooLarge& e) {
    detail = e.what();
  }
  // Pixels grow about as width^2 (the margins do not), so step down until it fits.
  int width = style.width;
  auto fits = [&](int w) {
    try {
      return pixels_at(w) <= limits_.max_animation_pixels;
    } catch (const api::PictureTooLarge&) {
      return false;
    }
  };
  while (width > 100 && !fits(width)) width = std::max(100, static_cast<int>(width * 0.9));
  send_problem(res, {400, "Picture too large", detail + ": " + (fits(width) ? "ask for width=" + std::to_string(width) + " or less" :
                                                                             "even width=100 is over it (too many frames, or a tank too tall for its length)"), "", "width"}, req.path);
  return true;
}

void HttpApi::get_frame_png(const httplib::Request& req, httplib::Response& res) const {
  const auto style = frame_style_or_400(req, res);
  if (!style) return;
  const auto f = frame_or_404(req, res);
  if (!f) return;
  const auto& [job, results, k] = *f;
  if (frames_without_positions(req, res, *results)) return;
  try {
    const api::TankView view = api::view_of_case(job->case_json);
    if (picture_too_large(req, res, view, *style, api::highest_particle(*results, k), 1)) return;
    res.set_content(api::frame_png(*results, k, *style, view), "image/png");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {400, "Invalid parameter", e.what(), "", "color"}, req.path);
  }
}

void HttpApi::get_animation(const httplib::Request& req, httplib::Response& res) const {
  const auto style = frame_style_or_400(req, res);
  if (!style) return;
  const auto fps = integer_param(req, res, "fps", 10, 1, 50);
  if (!fps) return;
  auto job = job_or_404(req, res);
  if (!job) return;
  const auto results = jobs_.results(*job);
  if (!results || !results->contains("frames") || (*results)["frames"].empty()) {
    send_problem(res, {404, "Not produced", "this job has no frames yet: ask for outputs.frames in the case", "", "id"}, req.path);
    return;
  }
  if (frames_without_positions(req, res, *results)) return;
  try {
    const api::TankView view = api::view_of_case(job->case_json);
    if (picture_too_large(req, res, view, *style, api::highest_particle(*results), static_cast<double>((*results)["frames"].size()))) return;
    const int delay = static_cast<int>(std::lround(100.0 / static_cast<double>(*fps)));
    res.set_content(api::animation_gif(*results, *style, view, delay), "image/gif");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {400, "Invalid parameter", e.what(), "", "color"}, req.path);
  }
}

void HttpApi::get_frame_vtu(const httplib::Request& req, httplib::Response& res) const {
  const auto f = frame_or_404(req, res);
  if (!f) return;
  const auto& [job, results, k] = *f;
  try {
    res.set_header("Content-Disposition", "attachment; filename=\"" + job->id + "_frame_" + std::to_string(k) + ".vtu\"");
    res.set_content(api::frame_vtu(*results, k), "application/octet-stream");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {404, "Not produced", e.what(), "", "k"}, req.path);
  }
}

void HttpApi::get_plot(const httplib::Request& req, httplib::Response& res) const {
  auto job = job_or_404(req, res);
  if (!job) return;
  const std::string plot = req.matches[2];
  const auto results = jobs_.results(*job);
  const json empty = json::object();
  const json& r = results ? *results : empty;
  try {
    std::string svg;
    if (plot == "front") svg = api::front_svg(r);
    else if (plot == "energy") svg = api::energy_svg(r);
    else if (plot == "pressure_history") svg = api::pressure_history_svg(r);
    else if (plot == "wall_pressure") {
      double t = 0.9;
      if (req.has_param("t")) {
        const std::string v = req.get_param_value("t");
        char* end = nullptr;
        t = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(t)) {
          send_problem(res, {400, "Invalid parameter", "t must be a finite number of seconds, not '" + v + "'", "", "t"}, req.path);
          return;
        }
      }
      svg = api::wall_pressure_svg(r, t);
    }
    else {
      send_problem(res, {404, "Unknown plot", "plots: front, energy, wall_pressure, pressure_history", "", "plot"}, req.path);
      return;
    }
    res.set_content(svg, "image/svg+xml");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {404, "Not produced", e.what(), "", "plot"}, req.path);
  }
}

}  // namespace dambreak::service
