// The case schema: presets parse and round-trip; bad input names the field at fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "api/json/case_json.hpp"
#include "api/json/json_input.hpp"
#include "api/presets/presets.hpp"

namespace dambreak::api {
namespace {

using nlohmann::json;

std::string field_of_error(json body) {
  try {
    parse_and_validate_case(body);
  } catch (const CaseError& e) {
    return e.field;
  }
  return "(accepted)";
}

TEST(CaseJson, EveryPresetParsesAndRoundTrips) {
  for (const std::string& name : preset_names()) {
    const CaseConfig c = parse_and_validate_case(preset(name));
    const CaseConfig again = parse_and_validate_case(case_to_json(c));
    EXPECT_EQ(case_to_json(again), case_to_json(c)) << name;
    EXPECT_EQ(c.name, name);
  }
}

// The built-in cases are the files of api/presets/cases/, read here by their own parser: the
// executable serves each one unchanged, and none besides them.
TEST(CaseJson, PresetsAreTheCaseFiles) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DAMBREAK_PRESET_DIR)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    std::ifstream in(entry.path());
    const json on_disk = json::parse(in);
    EXPECT_EQ(preset(entry.path().stem().string()), on_disk) << entry.path();
  }
  EXPECT_EQ(files, preset_names().size());
}

TEST(CaseJson, BadInputNamesTheField) {
  json ok = preset("ritter");
  EXPECT_EQ(field_of_error(ok), "(accepted)");
  json b = ok;
  b["resolution"]["dx"] = -0.01;
  EXPECT_EQ(field_of_error(b), "/resolution/dx");
  b = ok, b["resolution"]["dx"] = 0;
  EXPECT_EQ(field_of_error(b), "/resolution/dx");
  b = ok, b["resolution"]["dx"] = "fine";
  EXPECT_EQ(field_of_error(b), "/resolution/dx");
  b = ok, b["tank"]["colour"] = "blue";
  EXPECT_EQ(field_of_error(b), "/tank/colour");
  b = ok, b["tank"]["overtopping"] = "spill";
  EXPECT_EQ(field_of_error(b), "/tank/overtopping");
  EXPECT_FALSE(case_to_json(parse_and_validate_case(ok))["tank"].contains("overtopping"));  // "stop", the default, is not echoed
  b = ok, b["tank"]["overtopping"] = "outflow";
  EXPECT_EQ(parse_and_validate_case(b).tank.overtopping, OvertoppingKind::Outflow);
  EXPECT_EQ(case_to_json(parse_and_validate_case(b))["tank"]["overtopping"], "outflow");
  b = ok, b["resolution"]["packing"] = "hexagonal";
  EXPECT_EQ(field_of_error(b), "/resolution/packing");
  EXPECT_FALSE(case_to_json(parse_and_validate_case(ok))["resolution"].contains("packing"));  // "lattice", the default, is not echoed
  b = ok, b["resolution"]["packing"] = "relaxed";
  EXPECT_EQ(case_to_json(parse_and_validate_case(b))["resolution"]["packing"], "relaxed");
  b["schemes"]["boundary"] = "repulsive";
  EXPECT_EQ(field_of_error(b), "/resolution/packing");  // the repulsive line fills no kernel's depth to relax against
  b = preset("triangular-sill"), b["schemes"]["boundary"] = "adami-slip";
  EXPECT_EQ(field_of_error(b), "/resolution/packing");  // walls taken from the fluid on a shaped scene need it relaxed
  b["resolution"]["packing"] = "relaxed";
  EXPECT_EQ(field_of_error(b), "(accepted)");
  b["schemes"]["boundary"] = "mdbc-slip";
  EXPECT_EQ(field_of_error(b), "/schemes/boundary");  // not yet right on violent shaped cases
  b["schemes"]["boundary"] = "mdbc-no-slip";
  EXPECT_EQ(field_of_error(b), "/schemes/boundary");
  b = preset("spheric-test2"), b["resolution"]["packing"] = "relaxed";
  EXPECT_EQ(field_of_error(b), "/resolution/packing");  // a 3D box tank's faces follow the lattice
  b = ok, b["water"][0]["x_max"] = 7.0;
  EXPECT_EQ(field_of_error(b), "/water/0/x_max");
  b = ok, b["schemes"]["kernel"] = "gaussian";
  EXPECT_EQ(field_of_error(b), "/schemes/kernel");
  b = ok, b["schemes"]["boundary"] = "mdbc-slip";
  EXPECT_EQ(field_of_error(b), "(accepted)");
  EXPECT_EQ(case_to_json(parse_and_validate_case(ok))["schemes"]["pair_precision"], "single");  // the default
  b = ok, b["schemes"]["pair_precision"] = "double";
  EXPECT_EQ(field_of_error(b), "(accepted)");
  EXPECT_EQ(case_to_json(parse_and_validate_case(b))["schemes"]["pair_precision"], "double");
  b = ok, b["schemes"]["pair_precision"] = "half";
  EXPECT_EQ(field_of_error(b), "/schemes/pair_precision");
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"every", 0.001}, {"cutoff_hz", 600.0}};
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/cutoff_hz");  // above Nyquist (500 Hz)
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"times", {0.1, 0.2}}, {"cutoff_hz", 10.0}};
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/cutoff_hz");  // not uniformly sampled
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"every", 0.001}, {"diameter", -0.01}};
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/diameter");
  b = preset("paper-obstacle-perforated"), b["schemes"]["boundary"] = "mdbc-slip";
  EXPECT_EQ(field_of_error(b), "/obstacles/0/slots/0/y_max");  // a 0.02 m slot is under 4 h
  b["schemes"]["boundary"] = "adami-slip";
  EXPECT_EQ(field_of_error(b), "/obstacles/0/slots/0/y_max");  // Adami's walls leak there too
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"every", 0.001}, {"placement", "inside"}};
  EXPECT_EQ(case_to_json(parse_and_validate_case(b))["outputs"]["wall_pressure"]["placement"], "inside");
  b["outputs"]["wall_pressure"]["placement"] = "ceiling";
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/placement");
  b = ok, b["schemes"]["pressure"] = "riemann", b["schemes"]["diffusion"] = "fourtakas";
  EXPECT_EQ(field_of_error(b), "/schemes/diffusion");  // the Riemann term dissipates density itself
  b["schemes"]["diffusion"] = "none";
  EXPECT_EQ(field_of_error(b), "(accepted)");
  b["time"]["cfl"] = 0.25;
  EXPECT_EQ(field_of_error(b), "/time/cfl");  // unstable there with Beeman (validate_case)
  b["time"]["cfl"] = 0.2;
  b["schemes"]["boundary"] = "repulsive";
  EXPECT_EQ(field_of_error(b), "/schemes/boundary");
  b["schemes"]["pressure"] = "godunov";
  EXPECT_EQ(field_of_error(b), "/schemes/pressure");
  b = ok, b["physics"]["manning_n"] = 0.0125;
  EXPECT_EQ(field_of_error(b), "(accepted)");
  EXPECT_EQ(case_to_json(parse_and_validate_case(b))["physics"]["manning_n"], 0.0125);
  EXPECT_FALSE(case_to_json(parse_and_validate_case(ok))["physics"].contains("manning_n"));  // echoed only where set
  b["physics"]["manning_n"] = -0.01;
  EXPECT_EQ(field_of_error(b), "/physics/manning_n");
  b["physics"]["manning_n"] = 0.5;  // no bed is that rough
  EXPECT_EQ(field_of_error(b), "/physics/manning_n");
  b = ok, b["surprise"] = 1;
  EXPECT_EQ(field_of_error(b), "/surprise");
  b = ok, b.erase("tank");
  EXPECT_EQ(field_of_error(b), "/tank");
  b = ok, b["time"]["cfl"] = 2.0;
  EXPECT_EQ(field_of_error(b), "/time/cfl");
  b = ok, b["validation"]["reference"] = "stoker";  // dry bed: Stoker does not apply
  EXPECT_EQ(field_of_error(b), "/validation/reference");
  b = ok, b["validation"]["sensor_y"] = 0.12;  // a wall sensor height means nothing to Ritter
  EXPECT_EQ(field_of_error(b), "/validation/sensor_y");
  json bu = preset("buchner");
  bu["validation"]["sensor_y"] = 0.12;
  EXPECT_EQ(field_of_error(bu), "(accepted)");
  bu["validation"]["sensor_y"] = 2.5;  // above the 2 m wall
  EXPECT_EQ(field_of_error(bu), "/validation/sensor_y");
  json o = preset("paper-obstacle-solid");
  o["obstacles"][0]["x_min"] = 1.19;  // through the right wall
  EXPECT_EQ(field_of_error(o), "/obstacles/0/x_min");
  o = preset("paper-obstacle-perforated");
  o["obstacles"][0]["slots"][1]["y_min"] = 0.01;  // overlaps the slot below
  EXPECT_EQ(field_of_error(o), "/obstacles/0/slots/1/y_min");
  o = preset("paper-obstacle-solid");
  o["outputs"]["frames"]["fields"] = {"x", "temperature"};
  EXPECT_EQ(field_of_error(o), "/outputs/frames/fields/1");
}

// A 3D case: the third axis is read, echoed and bounded; what 3D cannot run yet is refused at its field.
TEST(CaseJson, ThreeDimensionalCasesNameTheirFields) {
  const json box = json::parse(R"({"dimension": 3, "tank": {"length": 1.0, "height": 0.5, "width": 0.3},
    "water": [{"x_min": 0, "x_max": 0.4, "depth": 0.2, "z_range": [0.05, 0.25]}],
    "obstacles": [{"x_min": 0.6, "width": 0.1, "height": 0.1, "z_range": [0.1, 0.2]}],
    "resolution": {"dx": 0.02}, "time": {"end": 0.5}, "outputs": {"frames": {"times": [0.5], "fields": ["x", "y", "z", "vz"]}}})");
  ASSERT_EQ(field_of_error(box), "(accepted)");
  const CaseConfig c = parse_and_validate_case(box);
  EXPECT_EQ(c.dimension, 3);
  EXPECT_EQ(c.tank.width, 0.3);
  EXPECT_EQ(c.water[0].z_min, 0.05);
  EXPECT_EQ(c.obstacles[0].z_max, 0.2);
  const json echo = case_to_json(c);
  EXPECT_EQ(echo["dimension"], 3);
  EXPECT_EQ(echo["tank"]["width"], 0.3);
  EXPECT_EQ(parse_and_validate_case(echo).water[0].z_max, 0.25);  // the echo runs the same case
  EXPECT_FALSE(case_to_json(parse_and_validate_case(preset("ritter"))).contains("dimension"));  // 2D echoes unchanged
  auto with = [&](const char* pointer, json value) {
    json b = box;
    b[json::json_pointer(pointer)] = std::move(value);
    return field_of_error(b);
  };
  EXPECT_EQ(with("/dimension", 4), "/dimension");
  EXPECT_EQ(with("/dimension", 2.5), "/dimension");
  EXPECT_EQ(with("/tank/width", 0.05), "/tank/width");      // under 4 dx
  EXPECT_EQ(with("/water/0/z_range", json{0.2, 0.4}), "/water/0/z_range");  // beyond the width
  EXPECT_EQ(with("/water/0/z_range", json{0.2, 0.1}), "/water/0/z_range");
  EXPECT_EQ(with("/obstacles/0/z_range", json{0.1}), "/obstacles/0/z_range");
  EXPECT_EQ(with("/schemes", json{{"boundary", "mdbc-slip"}}), "(accepted)");  // mDBC's walls run in 3D
  EXPECT_EQ(with("/schemes", json{{"boundary", "mdbc-no-slip"}}), "(accepted)");
  EXPECT_EQ(with("/schemes", json{{"boundary", "repulsive"}}), "/schemes/boundary");
  EXPECT_EQ(with("/schemes", json{{"boundary", "adami-slip"}}), "/schemes/shifting");  // round a box, with shifting only
  EXPECT_EQ(with("/schemes", json{{"boundary", "adami-slip"}, {"shifting", "fickian"}}), "(accepted)");  // Adami's walls run in 3D
  EXPECT_EQ(with("/schemes", json{{"shifting", "fickian"}}), "(accepted)");  // shifting runs in 3D
  EXPECT_EQ(with("/physics", json{{"viscosity", "laminar-sps"}}), "(accepted)");  // SPS runs in 3D
  EXPECT_EQ(with("/schemes", json{{"pressure", "riemann"}, {"diffusion", "none"}}), "/time/cfl");  // CFL 0.2 > its 3D limit
  EXPECT_EQ(with("/gate", json{{"lift_speed", 1.0}}), "/gate");
  EXPECT_EQ(with("/outputs/gauges", json{{"every", 0.1}, {"x", {0.5}}}), "/outputs/gauges/z");  // (x, z) in 3D
  EXPECT_EQ(with("/outputs/gauges", json{{"every", 0.1}, {"x", {0.5}}, {"z", {0.4}}}), "/outputs/gauges/z/0");
  EXPECT_EQ(with("/outputs/gauges", json{{"every", 0.1}, {"x", {0.5}}, {"z", {0.15}}}), "(accepted)");
  EXPECT_EQ(with("/outputs/probes", json{{"every", 0.1}, {"points", {{{"x", 0.5}, {"y", 0.1}}}}}), "/outputs/probes");
  EXPECT_EQ(with("/outputs/frames/fields", json{"x", "w"}), "/outputs/frames/fields/1");
  json flat = preset("ritter");
  flat["tank"]["width"] = 0.2;
  EXPECT_EQ(field_of_error(flat), "/tank/width");  // a 2D case has no width
  flat = preset("ritter"), flat["water"][0]["z_range"] = {0.0, 0.1};
  EXPECT_EQ(field_of_error(flat), "/water/0/z_range");
  flat = preset("ritter"), flat["outputs"]["gauges"] = {{"every", 0.1}, {"x", {0.5}}, {"z", {0.1}}};
  EXPECT_EQ(field_of_error(flat), "/outputs/gauges/z");
  flat = preset("ritter"), flat["outputs"]["frames"] = {{"times", {0.1}}, {"fields", {"x", "z"}}};
  EXPECT_EQ(field_of_error(flat), "/outputs/frames/fields/1");
}

TEST(CaseJson, OverridesUseDottedPaths) {
  json b = preset("stoker");
  apply_override(b, "resolution.dx", "0.04");
  apply_override(b, "schemes.integrator", "symplectic");
  const CaseConfig c = parse_and_validate_case(b);
  EXPECT_DOUBLE_EQ(c.resolution.dx, 0.04);
  EXPECT_EQ(c.schemes.integrator, IntegratorKind::Symplectic);
  EXPECT_THROW(preset("no-such-case"), CaseError);
}

TEST(CaseJson, DefaultSoundSpeedIsPapers) {
  const CaseConfig c = parse_and_validate_case(preset("paper-obstacle-solid"));
  EXPECT_NEAR(sound_speed(c), std::sqrt(200 * 9.81 * 0.5), 1e-12);  // c = sqrt(200 g H), paper sec. 2.4
  EXPECT_NEAR(smoothing_length(c), 0.007, 1e-12);                     // paper's Table 1
}

std::string message_of_error(json body) {
  try {
    parse_and_validate_case(body);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(JsonInput, RefusesDeepNestingOverflowAndMalformedText) {
  // 150,000 nested arrays once overflowed an HTTP thread's stack when the DOM was copied.
  const std::string deep = std::string(150000, '[') + std::string(150000, ']');
  try {
    parse_json_input(deep);
    ADD_FAILURE() << "deep nesting accepted";
  } catch (const JsonInputError& e) {
    EXPECT_NE(std::string(e.what()).find("deeper than 64"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_json_input(std::string(64, '[') + std::string(64, ']')));
  EXPECT_THROW(parse_json_input(std::string(65, '[') + std::string(65, ']')), JsonInputError);
  try {
    parse_json_input(R"({"physics": {"c0": 1e400}})");
    ADD_FAILURE() << "1e400 accepted";
  } catch (const JsonInputError& e) {
    EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
  }
  try {
    parse_json_input(R"({"tank": )");
    ADD_FAILURE() << "truncated JSON accepted";
  } catch (const JsonInputError& e) {
    EXPECT_EQ(e.byte, 10u) << e.what();
  }
  EXPECT_EQ(parse_json_input(preset("ritter").dump()), preset("ritter"));
}

TEST(CaseJson, CountsAreLimitedAndNamed) {
  json b = preset("paper-obstacle-solid");
  b["outputs"]["gauges"] = {{"x", std::vector<double>(40000, 0.5)}, {"every", 0.01}};
  EXPECT_EQ(field_of_error(b), "/outputs/gauges/x");
  EXPECT_NE(message_of_error(b).find("has 40000 entries; at most 256 are allowed (max_gauges)"), std::string::npos) << message_of_error(b);
  b["outputs"]["gauges"]["x"] = std::vector<double>(CountLimits::max_gauges, 0.5);
  EXPECT_EQ(field_of_error(b), "(accepted)");

  b = preset("paper-obstacle-solid");
  b["outputs"]["probes"] = {{"points", json::array()}, {"every", 0.01}};
  for (int i = 0; i < 257; ++i) b["outputs"]["probes"]["points"].push_back({{"x", 0.1}, {"y", 0.1}});
  EXPECT_EQ(field_of_error(b), "/outputs/probes/points");
  b = preset("paper-obstacle-solid");
  b["water"] = json::array();
  for (int i = 0; i < 17; ++i) b["water"].push_back({{"x_min", 0.01 * i}, {"x_max", 0.01 * i + 0.01}, {"depth", 0.1}});
  EXPECT_EQ(field_of_error(b), "/water");
  b = preset("paper-obstacle-solid");
  b["obstacles"][0]["slots"] = json::array();
  for (int i = 0; i < 33; ++i) b["obstacles"][0]["slots"].push_back({{"y_min", 0.001 * i}, {"y_max", 0.001 * i + 0.0005}});
  EXPECT_EQ(field_of_error(b), "/obstacles/0/slots");
  b = preset("paper-obstacle-solid");
  b["outputs"]["frames"] = {{"times", std::vector<double>(10001, 0.1)}};
  EXPECT_EQ(field_of_error(b), "/outputs/frames/times");
  b["outputs"]["frames"] = {{"times", {0.1}}, {"fields", {"x", "y", "x"}}};
  EXPECT_EQ(field_of_error(b), "/outputs/frames/fields/2");
}

TEST(CaseJson, SamplingFasterThanTheTimeStepIsRefusedBeforeTheRun) {
  json b = preset("paper-obstacle-solid");
  const double dt = acoustic_time_step(parse_and_validate_case(b));  // CFL h / c0
  b["outputs"]["gauges"] = {{"x", {0.5}}, {"every", 1e-9}};
  EXPECT_EQ(field_of_error(b), "/outputs/gauges/every");
  EXPECT_NE(message_of_error(b).find("faster than the time step"), std::string::npos) << message_of_error(b);
  b["outputs"]["gauges"]["every"] = dt;
  EXPECT_EQ(field_of_error(b), "(accepted)");
  // Listed times closer than a step, or listed twice, would force a step of zero length.
  b["outputs"]["gauges"] = {{"x", {0.5}}, {"times", {0.3, 0.1, 0.3}}};
  EXPECT_EQ(field_of_error(b), "/outputs/gauges/times");
  b["outputs"]["gauges"]["times"] = {0.3, 0.1, 0.3 + 1.01 * dt};
  EXPECT_EQ(field_of_error(b), "(accepted)");
}

TEST(CaseJson, DottedOverridePathsAreShallow) {
  json b = preset("ritter");
  std::string path = "a";
  for (int i = 0; i < 100000; ++i) path += ".a";
  EXPECT_THROW(set_by_dotted_path(b, path, 1), CaseError);
  EXPECT_EQ(b, preset("ritter"));
}

}  // namespace
}  // namespace dambreak::api
