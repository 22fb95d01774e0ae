// Result parts over real HTTP: CSV of every time series, frame pictures and the animation,
// plots of jobs with no sample yet, the comparison of two jobs, and the bodies made once.
#include "service_suite.hpp"

namespace dambreak::test {
namespace {

INSTANTIATE_TEST_SUITE_P(Store, Service, ::testing::Values("files", "postgresql"), [](const auto& info) { return info.param; });

// CSV of every time series: a header with units, and the JSON's numbers read back unchanged.
TEST_P(Service, TimeSeriesAsCsvCarryTheJsonNumbers) {
  TestServer server(store("csv"));
  auto c = server.client();
  json body = small_paper_case();
  body["set"]["outputs.gauges"] = {{"x", {0.2, 0.5}}, {"every", 0.01}};
  body["set"]["outputs.probes"] = {{"points", {{{"x", 0.1}, {"y", 0.05}}, {{"x", 1.1}, {"y", 0.3}}}}, {"every", 0.01}};
  const std::string id = submit(c, body);
  ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  // part -> (JSON key of one column's values, which CSV column, matrix entry or -1)
  const std::vector<std::tuple<std::string, std::string, int, int>> checks = {
      {"front", "x", 1, -1}, {"gauges", "depth", 2, 1}, {"pressure", "pressure", 2, 1}, {"energy", "kinetic", 1, -1},
      {"splash", "height", 1, -1}, {"runup", "height", 1, -1}, {"wall_pressure", "pressure", 3, 2}, {"cavities", "area", 1, -1}};
  for (const auto& [part, key, column, entry] : checks) {
    const json j = body_of(c.Get("/jobs/" + id + "/results/" + part));
    auto r = c.Get("/jobs/" + id + "/results/" + part + "?format=csv");
    ASSERT_EQ(r->status, 200) << part << ": " << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "text/csv; charset=utf-8");
    std::stringstream lines(r->body);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header.rfind("t [s],", 0), 0u) << part << ": " << header;
    std::size_t row = 0, nulls = 0;
    for (std::string line; std::getline(lines, line); ++row) {
      const auto cells = split(line);
      ASSERT_EQ(cells.size(), split(header).size()) << part << " row " << row;
      EXPECT_EQ(std::strtod(cells[0].c_str(), nullptr), j["t"][row].get<double>()) << part;
      const json& v = entry < 0 ? j[key][row] : j[key][row][static_cast<std::size_t>(entry)];
      if (v.is_null()) {
        EXPECT_EQ(cells[static_cast<std::size_t>(column)], "") << part;
        ++nulls;
      } else {
        EXPECT_EQ(std::strtod(cells[static_cast<std::size_t>(column)].c_str(), nullptr), v.get<double>()) << part << " row " << row;
      }
    }
    EXPECT_EQ(row, j["t"].size()) << part;
    EXPECT_GT(row, 5u) << part;
  }
  auto header_of = [&](const std::string& part) {
    const std::string b = c.Get("/jobs/" + id + "/results/" + part, {{"Accept", "text/csv"}})->body;
    return b.substr(0, b.find('\n'));
  };
  EXPECT_EQ(header_of("gauges"), "t [s],depth at x=0.2 [m],depth at x=0.5 [m]");
  EXPECT_EQ(header_of("pressure"), "t [s],p at (x y)=(0.1 0.05) [Pa],p at (x y)=(1.1 0.3) [Pa]");
  EXPECT_EQ(header_of("wall_pressure").substr(0, 25), "t [s],p at y=0.01 [Pa],p ");
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/stats?format=csv")->status, 400);
  // The ParaView form of a frame (its contents are checked by meshio in vtk_read_back).
  auto vtu = c.Get("/jobs/" + id + "/results/frames/0.vtu");
  ASSERT_EQ(vtu->status, 200);
  const std::size_t particles = body_of(c.Get("/jobs/" + id + "/results/frames/0"))["particles"];
  EXPECT_EQ(vtu->body.rfind("<?xml", 0), 0u);
  EXPECT_NE(vtu->body.find("NumberOfPoints=\"" + std::to_string(particles) + "\""), std::string::npos);
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/frames/9.vtu")->status, 404);
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/front?format=xml")->status, 400);
}

// Frames are stored apart, each once (a file or a row), the rest without them; every route serves
// them as before, from the store once the job has ended, and a server started later reads them back.
TEST_P(Service, FramesAreStoredApartAndServedWhole) {
  const TestStore where = store("frames-apart");
  json body = small_paper_case();
  body["set"]["outputs.frames"] = {{"every", 0.01}, {"fields", {"x", "y", "p"}}};
  std::string id;
  json frame29;
  {
    TestServer server(where);
    auto c = server.client();
    id = submit(c, body);
    ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
    const json times = body_of(c.Get("/jobs/" + id + "/results/frames"));
    ASSERT_EQ(times["times"].size(), 31u) << times.dump().substr(0, 300);  // t = 0, 0.01, ..., 0.3
    for (std::size_t k = 0; k < 31; ++k) {
      const json f = body_of(c.Get("/jobs/" + id + "/results/frames/" + std::to_string(k)));
      EXPECT_NEAR(f["t"].get<double>(), 0.01 * static_cast<double>(k), 1e-9) << k;
      EXPECT_GT(f["particles"].get<int>(), 100) << k;
    }
    frame29 = body_of(c.Get("/jobs/" + id + "/results/frames/29?fields=x,y,p"));
  }
  if (where.database.empty()) {
    const auto folder = where.dir / "jobs" / id;
    const json rest = json::parse(std::ifstream(folder / "result.json"));
    EXPECT_FALSE(rest.contains("frames"));
    EXPECT_EQ(rest["frames_kept_apart"], 31);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder / "frames"), std::filesystem::directory_iterator()), 31);
  } else {
    pg::Connection db(where.database);
    EXPECT_EQ(db.exec("SELECT count(*) FROM dambreak_frames WHERE id = $1", {id}).integer(0, 0), 31);
    EXPECT_EQ(db.exec("SELECT body::jsonb ? 'frames' FROM dambreak_results WHERE id = $1", {id}).text(0, 0), "f");
  }
  TestServer later(where);  // reads them from the store
  auto c = later.client();
  EXPECT_EQ(body_of(c.Get("/jobs/" + id + "/results/frames/29?fields=x,y,p")), frame29);
  EXPECT_FALSE(body_of(c.Get("/jobs/" + id + "/results")).dump().find("frames_kept_apart") != std::string::npos);
}

// Pictures over HTTP: a frame as PNG and every frame as a GIF, both decoded; bad parameters name
// themselves; a job without frames has no animation.
TEST_P(Service, FramePicturesAndAnimation) {
  service::ServiceLimits limits;
  limits.max_animation_pixels = 2e6;
  TestServer server(store("pictures"), 16, 1, limits);
  auto c = server.client();
  const std::string id = submit(c, small_paper_case());
  ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
  auto png = c.Get("/jobs/" + id + "/results/frames/1.png?color=speed&scale=percentile&width=300");
  ASSERT_EQ(png->status, 200) << png->body;
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  const api::Image frame = api::decode_png(png->body);
  auto gif = c.Get("/jobs/" + id + "/results/animation.gif?color=speed&scale=percentile&width=300&fps=5");
  ASSERT_EQ(gif->status, 200) << gif->body;
  EXPECT_EQ(gif->get_header_value("Content-Type"), "image/gif");
  const api::DecodedGif anim = api::decode_gif(gif->body);
  ASSERT_EQ(anim.frames.size(), 2u);
  EXPECT_EQ(anim.delays_centiseconds[0], 20);
  EXPECT_EQ(anim.width, frame.width);  // both frames reach the same height here, so one layout
  for (const auto& [query, param] : std::vector<std::pair<std::string, std::string>>{
           {"scale=log", "scale"}, {"width=abc", "width"}, {"width=99999", "width"}, {"color=temperature", "color"}, {"fps=0", "fps"}}) {
    auto bad = c.Get("/jobs/" + id + "/results/animation.gif?" + query);
    EXPECT_EQ(bad->status, 400) << query;
    EXPECT_EQ(body_of(bad)["parameter"], param) << query << ": " << bad->body;
  }
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/frames/0.png?scale=log")->status, 400);
  for (const std::string route : {"animation.gif", "frames/0.png"}) {  // 2 frames (or 1) of 4180 x 2076: over 2 M pixels
    auto huge = c.Get("/jobs/" + id + "/results/" + route + "?width=4000");
    EXPECT_EQ(huge->status, 400) << route;
    EXPECT_EQ(body_of(huge)["parameter"], "width");
    EXPECT_NE(body_of(huge)["detail"].get<std::string>().find("ask for width="), std::string::npos) << huge->body;
  }
  json no_frames = small_paper_case(0.05);
  no_frames["set"].erase("outputs.frames.times");
  no_frames["set"]["outputs"] = {{"front", {{"every", 0.01}}}};
  const std::string plain = submit(c, no_frames);
  wait_for_job(c, plain);
  EXPECT_EQ(c.Get("/jobs/" + plain + "/results/animation.gif")->status, 404);
}

// Found by the request fuzzer: wall_pressure.svg of a job with no sample yet read past the
// empty series and the server crashed. Every plot of a queued job answers, and the server stays up.
TEST_P(Service, PlotsOfJobsWithNoSampleYet) {
  TestServer server(store("no-sample"), 16, 0);  // no worker: the jobs stay queued
  auto c = server.client();
  for (const char* preset : {"buchner", "martin-moyce", "ritter", "paper-obstacle-solid"}) {
    const std::string id = submit(c, {{"preset", preset}});
    for (const char* plot : {"front", "energy", "wall_pressure", "pressure_history"}) {
      auto r = c.Get("/jobs/" + id + "/results/" + plot + ".svg?t=0.05");
      ASSERT_TRUE(r) << preset << " " << plot << ": no answer";
      EXPECT_TRUE(r->status == 200 || r->status == 404) << preset << " " << plot << ": " << r->status << " " << r->body;
      if (r->status == 200) {
        EXPECT_NE(r->body.find("<svg"), std::string::npos) << preset << " " << plot;
      }
    }
  }
  EXPECT_EQ(c.Get("/health")->status, 200);
}

TEST_P(Service, ComparesTwoJobs) {
  TestServer server(store("compare"), 16, 2);
  auto c = server.client();
  const json set{{"resolution.dx", 0.02}, {"time.end", 1.0}};
  const std::string solid = submit(c, {{"preset", "paper-obstacle-solid"}, {"set", set}});
  const std::string holes = submit(c, {{"preset", "paper-obstacle-perforated"}, {"set", set}});
  ASSERT_EQ(wait_for_job(c, solid, 120)["status"], "successful");
  ASSERT_EQ(wait_for_job(c, holes, 120)["status"], "successful");
  const json cmp = body_of(c.Get(("/compare?a=" + solid + "&b=" + holes).c_str()));
  ASSERT_EQ(cmp["a"]["at"].size(), 3u);
  EXPECT_DOUBLE_EQ(cmp["a"]["at"][2]["t"].get<double>(), 0.9);
  EXPECT_TRUE(cmp["a"]["at"][0]["splash_height"].is_number());
  EXPECT_TRUE(cmp["b"]["at"][1]["cavity_area"].is_number());
  EXPECT_TRUE(cmp["difference_b_minus_a"]["dissipated_fraction"].is_number());
  EXPECT_EQ(c.Get(("/compare?a=" + solid).c_str())->status, 400);
  EXPECT_EQ(c.Get(("/compare?a=" + solid + "&b=job-424242").c_str())->status, 404);
}

// A result part's body is made once a snapshot and key: again for a new snapshot or key, and a
// snapshot that is gone is never matched, even by a new one at its address.
TEST(ResultBodies, OneBodyASnapshotAndKey) {
  service::ResultBodies bodies;
  int made = 0;
  auto make = [&] { return "body " + std::to_string(++made); };
  auto first = std::make_shared<const json>(json{{"t", 1}});
  EXPECT_EQ(*bodies.get(first, "energy json running", make), "body 1");
  EXPECT_EQ(*bodies.get(first, "energy json running", make), "body 1");
  EXPECT_EQ(*bodies.get(first, "energy json successful", make), "body 2");  // the status is part of the key
  EXPECT_EQ(*bodies.get(first, "front json running", make), "body 3");
  auto second = std::make_shared<const json>(json{{"t", 2}});
  EXPECT_EQ(*bodies.get(second, "energy json running", make), "body 4");
  first.reset();
  for (int k = 0; k < 100; ++k) {  // snapshots come and go, some at a freed one's address
    auto next = std::make_shared<const json>(json{{"t", 3 + k}});
    EXPECT_EQ(*bodies.get(next, "energy json running", make), "body " + std::to_string(5 + k));
  }
  EXPECT_EQ(*bodies.get(second, "energy json running", make), "body 4");  // still held: still kept
}

}  // namespace
}  // namespace dambreak::test
