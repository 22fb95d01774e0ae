// The case schema: presets parse and round-trip; bad input names the field at fault.
#include <gtest/gtest.h>

#include "api/case_json.hpp"
#include "api/presets.hpp"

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
  b = ok, b["water"][0]["x_max"] = 7.0;
  EXPECT_EQ(field_of_error(b), "/water/0/x_max");
  b = ok, b["schemes"]["kernel"] = "gaussian";
  EXPECT_EQ(field_of_error(b), "/schemes/kernel");
  b = ok, b["schemes"]["boundary"] = "mdbc-slip";
  EXPECT_EQ(field_of_error(b), "(accepted)");
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"every", 0.001}, {"cutoff_hz", 600.0}};
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/cutoff_hz");  // above Nyquist (500 Hz)
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"times", {0.1, 0.2}}, {"cutoff_hz", 10.0}};
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/cutoff_hz");  // not uniformly sampled
  b = ok, b["outputs"]["wall_pressure"] = {{"y", {0.1}}, {"every", 0.001}, {"diameter", -0.01}};
  EXPECT_EQ(field_of_error(b), "/outputs/wall_pressure/diameter");
  b = preset("paper-obstacle-perforated"), b["schemes"]["boundary"] = "mdbc-slip";
  EXPECT_EQ(field_of_error(b), "/obstacles/0/slots/0/y_max");  // a 0.02 m slot is under 4 h
  b = ok, b["surprise"] = 1;
  EXPECT_EQ(field_of_error(b), "/surprise");
  b = ok, b.erase("tank");
  EXPECT_EQ(field_of_error(b), "/tank");
  b = ok, b["time"]["cfl"] = 2.0;
  EXPECT_EQ(field_of_error(b), "/time/cfl");
  b = ok, b["validation"]["reference"] = "stoker";  // dry bed: Stoker does not apply
  EXPECT_EQ(field_of_error(b), "/validation/reference");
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

}  // namespace
}  // namespace dambreak::api
