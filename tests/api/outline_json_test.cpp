// Beds and obstacle outlines in the case JSON: points, CSV text and GeoJSON give the same
// geometry; each malformed form is refused at its own pointer.
#include <gtest/gtest.h>

#include "api/json/case_json.hpp"
#include "api/json/outline_json.hpp"
#include "api/json/result_json.hpp"
#include "engine/scene/scene.hpp"

namespace dambreak::api {
namespace {

using nlohmann::json;

json sill_case(json bed, json polygon) {
  return {{"tank", {{"length", 4.0}, {"height", 1.0}, {"bed", bed}}},
          {"water", {{{"x_min", 0.0}, {"x_max", 1.5}, {"depth", 0.4}}, {{"x_min", 2.5}, {"x_max", 4.0}, {"level", 0.2}}}},
          {"obstacles", {{{"polygon", polygon}}}},
          {"resolution", {{"dx", 0.02}}},
          {"time", {{"end", 0.1}}}};
}

const json kBed = json::array({{0, 0}, {1.5, 0}, {2.0, 0.3}, {2.5, 0}, {4.0, 0.1}});
const json kWedge = json::array({{3.0, 0.02}, {3.4, 0.02}, {3.2, 0.45}});

std::string field_of_error(const json& body) {
  try {
    parse_and_validate_case(body);
  } catch (const CaseError& e) {
    return e.field;
  }
  return "(accepted)";
}

TEST(OutlineJson, PointsCsvAndGeoJsonGiveOneGeometry) {
  const CaseConfig points = parse_and_validate_case(sill_case(kBed, kWedge));
  const json csv_bed{{"csv", "x,y  # metres\n0,0\n1.5;0\n2.0\t0.3\n\n2.5 0\n4.0,0.1\n"}};
  const json csv_wedge{{"csv", "3.0,0.02\n3.4,0.02\n3.2,0.45\n3.0,0.02\n"}};  // closed: the last point dropped
  const CaseConfig csv = parse_and_validate_case(sill_case(csv_bed, csv_wedge));
  const json geo_bed{{"geojson", {{"type", "LineString"}, {"coordinates", kBed}}}};
  const json geo_wedge{{"geojson",
                        {{"type", "Feature"},
                         {"properties", json::object()},
                         {"geometry", {{"type", "Polygon"}, {"coordinates", {{{3.0, 0.02}, {3.4, 0.02}, {3.2, 0.45}, {3.0, 0.02}}}}}}}}};
  const CaseConfig geo = parse_and_validate_case(sill_case(geo_bed, geo_wedge));
  for (const CaseConfig* c : {&csv, &geo}) {
    EXPECT_EQ(c->tank.bed, points.tank.bed);
    EXPECT_EQ(c->obstacles[0].outline, points.obstacles[0].outline);
  }
  EXPECT_EQ(points.obstacles[0].outline.size(), 3u);
  EXPECT_DOUBLE_EQ(points.water[1].depth, 0.2);  // `level`
  // The JSON written back reads to the same case.
  EXPECT_EQ(case_to_json(parse_and_validate_case(case_to_json(points))), case_to_json(points));
}

TEST(OutlineJson, RefusesEachMalformedFormAtItsPointer) {
  EXPECT_EQ(field_of_error(sill_case(json::array({{0, 0}, {1.5}, {4, 0}}), kWedge)), "/tank/bed/1");
  EXPECT_EQ(field_of_error(sill_case(json::array({{0, 0}, {2.0, 0.1}, {1.5, 0}, {4, 0}}), kWedge)), "/tank/bed/2");  // not a function of x
  EXPECT_EQ(field_of_error(sill_case(json::array({{0, 0}, {3.0, 0}}), kWedge)), "/tank/bed/1");  // short of the right wall
  EXPECT_EQ(field_of_error(sill_case(json::array({{0, 0}, {4.0, 0.99}}), kWedge)), "/tank/bed/1");  // at the top of the walls
  EXPECT_EQ(field_of_error(sill_case({{"csv", "0,0\n1,x\n"}}, kWedge)), "/tank/bed/csv");
  EXPECT_EQ(field_of_error(sill_case({{"csv", ""}}, kWedge)), "/tank/bed/csv");
  EXPECT_EQ(field_of_error(sill_case({{"geojson", {{"type", "Polygon"}, {"coordinates", json::array()}}}}, kWedge)), "/tank/bed/geojson/type");
  EXPECT_EQ(field_of_error(sill_case({{"svg", "M 0 0"}}, kWedge)), "/tank/bed");
  EXPECT_EQ(field_of_error(sill_case(kBed, json::array({{3.0, 0.1}, {3.4, 0.4}, {3.4, 0.1}, {3.0, 0.4}}))), "/obstacles/0/polygon/0");  // bow tie
  EXPECT_EQ(field_of_error(sill_case(kBed, json::array({{3.0, 0.1}, {3.4, 0.1}}))), "/obstacles/0/polygon");
  EXPECT_EQ(field_of_error(sill_case(kBed, json::array({{0.01, 0.1}, {3.4, 0.1}, {3.2, 0.4}}))), "/obstacles/0/polygon/0");  // in the wall
  const json holed{{"geojson", {{"type", "Polygon"}, {"coordinates", {{{3, 0.1}, {3.4, 0.1}, {3.2, 0.4}, {3, 0.1}}, {{3.1, 0.15}, {3.2, 0.15}, {3.15, 0.2}, {3.1, 0.15}}}}}}};
  EXPECT_EQ(field_of_error(sill_case(kBed, holed)), "/obstacles/0/polygon/geojson/coordinates/1");
  const json open_ring{{"geojson", {{"type", "Polygon"}, {"coordinates", {{{3, 0.1}, {3.4, 0.1}, {3.2, 0.4}, {3.1, 0.3}}}}}}};
  EXPECT_EQ(field_of_error(sill_case(kBed, open_ring)), "/obstacles/0/polygon/geojson/coordinates/0");
  const json z{{"geojson", {{"type", "LineString"}, {"coordinates", {{0, 0, 1}, {4, 0, 1}}}}}};
  EXPECT_EQ(field_of_error(sill_case(z, kWedge)), "/tank/bed/geojson/coordinates/0");
  json both = sill_case(kBed, kWedge);
  both["obstacles"][0]["width"] = 0.1;
  EXPECT_EQ(field_of_error(both), "/obstacles/0/width");
  json level_and_depth = sill_case(kBed, kWedge);
  level_and_depth["water"][1]["depth"] = 0.2;
  EXPECT_EQ(field_of_error(level_and_depth), "/water/1/level");
  // A sliver thinner than a spacing, at the vertex where it thins.
  EXPECT_EQ(field_of_error(sill_case(kBed, json::array({{3.0, 0.3}, {3.6, 0.3}, {3.6, 0.31}}))).rfind("/obstacles/0/polygon/", 0), 0u);
  // References made for flat floors refuse a bed.
  json ritter = sill_case(kBed, kWedge);
  ritter["validation"] = {{"reference", "ritter"}, {"times", {0.1}}, {"x_range", {0.5, 3.5}}};
  EXPECT_EQ(field_of_error(ritter), "/validation/reference");
}

// A face sensor names its obstacle by index or by name, and sits on the face there.
TEST(OutlineJson, FaceSensorsFindTheirEdgeByIndexOrName) {
  json c = sill_case(kBed, kWedge);
  c["obstacles"][0]["name"] = "wedge";
  c["outputs"] = {{"face_pressure", {{"every", 0.01},
                                     {"sensors", {{{"obstacle", "wedge"}, {"edge", 1}, {"distance", 0.1}},
                                                  {{"obstacle", 0}, {"edge", 1}, {"distance", 0.1}},
                                                  {{"edge", 0}, {"distance", 0.75}},
                                                  {{"point", {1.75, 0.15}}}}}}}};
  const CaseConfig parsed = parse_and_validate_case(c);
  EXPECT_EQ(case_to_json(parse_and_validate_case(case_to_json(parsed))), case_to_json(parsed));
  c["outputs"]["face_pressure"]["sensors"][0]["obstacle"] = "sill";
  EXPECT_EQ(field_of_error(c), "/outputs/face_pressure/sensors/0/obstacle");
  c["outputs"]["face_pressure"]["sensors"][0] = {{"edge", 4}, {"distance", 0.1}};  // the bed has edges 0 to 3
  EXPECT_EQ(field_of_error(c), "/outputs/face_pressure/sensors/0/edge");
  c["outputs"]["face_pressure"]["sensors"][0] = {{"edge", 0}, {"distance", 2.0}};  // past the edge's 1.5 m
  EXPECT_EQ(field_of_error(c), "/outputs/face_pressure/sensors/0/distance");
  c["outputs"]["face_pressure"]["sensors"][0] = {{"point", {1.0, 0.3}}};  // in the water, off every face
  EXPECT_EQ(field_of_error(c), "/outputs/face_pressure/sensors/0/point");
  c["outputs"]["face_pressure"]["sensors"][0] = {{"obstacle", 0}, {"edge", 0}, {"distance", 0.2}};  // the wedge's buried foot
  EXPECT_EQ(field_of_error(c), "/outputs/face_pressure/sensors/0");
  json twice = sill_case(kBed, kWedge);
  twice["obstacles"] = {{{"polygon", kWedge}, {"name", "a"}}, {{"x_min", 0.6}, {"width", 0.1}, {"height", 0.1}, {"name", "a"}}};
  EXPECT_EQ(field_of_error(twice), "/obstacles/1/name");
}

// Water as a polygon (a layer along a slope): its box is the block's, and it round-trips.
TEST(OutlineJson, WaterMayBeAPolygon) {
  json c = sill_case(kBed, kWedge);
  c["water"][0] = {{"polygon", {{"csv", "0,0\n1.5,0\n1.5,0.3\n0,0.4\n"}}}, {"velocity", {0.5, 0}}};
  const CaseConfig parsed = parse_and_validate_case(c);
  const WaterBlock& w = parsed.water[0];
  EXPECT_EQ(w.outline.size(), 4u);
  EXPECT_DOUBLE_EQ(w.x_min, 0.0);
  EXPECT_DOUBLE_EQ(w.x_max, 1.5);
  EXPECT_DOUBLE_EQ(w.depth, 0.4);
  EXPECT_DOUBLE_EQ(w.vx, 0.5);
  EXPECT_EQ(case_to_json(parse_and_validate_case(case_to_json(parsed))), case_to_json(parsed));
  c["water"][0]["depth"] = 0.2;
  EXPECT_EQ(field_of_error(c), "/water/0/depth");
  c["water"][0].erase("depth");
  c["water"][0]["polygon"] = json::array({{0, 0}, {1.5, 0.3}, {1.5, 0}, {0, 0.3}});
  EXPECT_EQ(field_of_error(c), "/water/0/polygon/0");  // crosses itself
}

// A plate along an open polyline (a baffle, a weir plate): its outline is the line moved half its
// thickness to each side, so a straight vertical plate is the rectangle, to the last particle; a
// bent one has mitred corners; it round-trips; each fault is refused at the polyline's point.
TEST(OutlineJson, APlateAlongAPolylineIsItsOutline) {
  json plate = sill_case(kBed, kWedge);
  plate["obstacles"][0] = {{"polyline", {{0.8, 0.05}, {0.8, 0.35}}}, {"thickness", 0.04}, {"name", "baffle"}};
  const CaseConfig parsed = parse_and_validate_case(plate);
  const Path rectangle{{0.82, 0.05}, {0.82, 0.35}, {0.78, 0.35}, {0.78, 0.05}};  // right side up, left side down
  ASSERT_EQ(parsed.obstacles[0].outline.size(), rectangle.size());
  for (std::size_t k = 0; k < rectangle.size(); ++k) {
    EXPECT_NEAR(parsed.obstacles[0].outline[k].x, rectangle[k].x, 1e-12) << k;
    EXPECT_NEAR(parsed.obstacles[0].outline[k].y, rectangle[k].y, 1e-12) << k;
  }
  json polygon = sill_case(kBed, kWedge);
  polygon["obstacles"][0] = {{"polygon", json::array({{0.82, 0.05}, {0.82, 0.35}, {0.78, 0.35}, {0.78, 0.05}})}, {"name", "baffle"}};
  const Scene from_plate = build_scene(parsed), from_polygon = build_scene(parse_and_validate_case(polygon));
  ASSERT_EQ(from_plate.walls.size(), from_polygon.walls.size());
  ASSERT_EQ(from_plate.fluid.size(), from_polygon.fluid.size());
  for (Eigen::Index i = 0; i < from_plate.walls.x.size(); ++i) {
    ASSERT_NEAR(from_plate.walls.x[i], from_polygon.walls.x[i], 1e-12) << i;
    ASSERT_NEAR(from_plate.walls.y[i], from_polygon.walls.y[i], 1e-12) << i;
  }
  const json echo = case_to_json(parsed);
  EXPECT_EQ(echo["obstacles"][0]["polyline"], json::array({{0.8, 0.05}, {0.8, 0.35}}));
  EXPECT_EQ(echo["obstacles"][0]["thickness"], 0.04);
  EXPECT_EQ(case_to_json(parse_and_validate_case(echo)), echo);
  // A weir plate bent at a right angle: a mitred outer corner 0.02 m out along the bisector.
  plate["obstacles"][0] = {{"polyline", {{"csv", "0.6,0.05\n0.6,0.3\n0.9,0.3\n"}}}, {"thickness", 0.04}};
  const Path bent = parse_and_validate_case(plate).obstacles[0].outline;
  ASSERT_EQ(bent.size(), 6u);
  EXPECT_NEAR(bent[1].x, 0.62, 1e-12);
  EXPECT_NEAR(bent[1].y, 0.28, 1e-12);  // the inner corner
  EXPECT_NEAR(bent[4].x, 0.58, 1e-12);
  EXPECT_NEAR(bent[4].y, 0.32, 1e-12);  // the outer corner
  auto with_plate = [&](json line, json thickness) {
    json c = sill_case(kBed, kWedge);
    c["obstacles"][0] = {{"polyline", std::move(line)}, {"thickness", std::move(thickness)}};
    return field_of_error(c);
  };
  const json straight = json::array({{0.8, 0.05}, {0.8, 0.35}});
  EXPECT_EQ(with_plate(straight, 0.0), "/obstacles/0/thickness");
  EXPECT_EQ(with_plate(straight, 0.01), "/obstacles/0/thickness");  // under the spacing, 0.02 m
  EXPECT_EQ(with_plate(json::array({{0.8, 0.05}}), 0.04), "/obstacles/0/polyline");
  EXPECT_EQ(with_plate(json::array({{0.8, 0.05}, {0.8, 0.05}, {0.8, 0.3}}), 0.04), "/obstacles/0/polyline/0");
  EXPECT_EQ(with_plate(json::array({{0.6, 0.1}, {0.9, 0.3}, {0.9, 0.1}, {0.6, 0.3}}), 0.04).rfind("/obstacles/0/polyline/", 0), 0u);  // crosses itself
  EXPECT_EQ(with_plate(json::array({{0.02, 0.1}, {0.4, 0.1}}), 0.04), "/obstacles/0/polyline/0");  // in the wall
  EXPECT_EQ(with_plate(json::array({{0.6, 0.1}, {0.9, 0.1}, {0.6, 0.12}}), 0.04).rfind("/obstacles/0/polyline/", 0), 0u);  // folds back
  json both = plate;
  both["obstacles"][0]["polygon"] = kWedge;
  EXPECT_EQ(field_of_error(both), "/obstacles/0/polyline");
}

// Relaxed packing (resolution.packing) is echoed, and the result's stats say what it did; a scene
// of rectangles on the lattice says nothing of it.
TEST(OutlineJson, RelaxedPackingIsEchoedAndReported) {
  json c = sill_case(kBed, kWedge);
  c["resolution"]["packing"] = "relaxed";
  const CaseConfig parsed = parse_and_validate_case(c);
  EXPECT_EQ(case_to_json(parsed)["resolution"]["packing"], "relaxed");
  RunStats stats;
  stats.scene = build_scene(parsed).summary;
  const json packing = stats_json(stats)["scene"]["packing"];
  EXPECT_EQ(packing["iterations"], 200);
  EXPECT_GT(packing["moved"].get<int>(), 0);
  EXPECT_GT(packing["largest_move"].get<double>(), 0.0);
  EXPECT_LE(packing["largest_move"].get<double>(), 0.02 * (1 + 1e-9));  // at most a spacing from its start
  EXPECT_LT(packing["residual_after"].get<double>(), packing["residual_before"].get<double>());
  RunStats lattice;
  lattice.scene = build_scene(parse_and_validate_case(sill_case(kBed, kWedge))).summary;
  EXPECT_FALSE(stats_json(lattice)["scene"].contains("packing"));
}

TEST(OutlineJson, CsvAllowsOneHeaderAndCommentsOnly) {
  EXPECT_EQ(points_from_csv("x,y\n1,2\n", "/p").size(), 1u);
  EXPECT_THROW(points_from_csv("x,y\nu,v\n1,2\n", "/p"), CaseError);  // a second line of words
  EXPECT_THROW(points_from_csv("1,2\nx,y\n", "/p"), CaseError);       // words after a point
  EXPECT_THROW(points_from_csv("1,2,3\n", "/p"), CaseError);
  EXPECT_THROW(points_from_csv("1,2,3\n4,5\n", "/p"), CaseError);  // a row of numbers is no header to skip
  EXPECT_THROW(points_from_csv("1,inf\n", "/p"), CaseError);
  EXPECT_EQ(points_from_csv("# outline\n1e-1 , 2.5E0\r\n", "/p")[0], (Point{0.1, 2.5}));
}

}  // namespace
}  // namespace dambreak::api
