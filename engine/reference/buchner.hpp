#pragma once
// Buchner (2002) / Zhou et al. (1999) wall pressure: tank 3.22 m, water column 1.2 m x 0.6 m
// against the left wall, sensors on the right (impact) wall: P1 at y = 0.16 m (`validation.sensor_y`
// moves it), P2 at 0.584 m, which only the run-up reaches. T = t sqrt(g/H), P = p / (rho g H),
// H = 0.6 m, time origin at release. Data as in ../shared/reference/ (digitised from Marrone et
// al. 2011, Fig. 5).
#include <span>
#include <vector>

#include "engine/reference/martin_moyce.hpp"

namespace dambreak {

std::span<const FrontPoint> buchner_p1();  // (T, P)
std::span<const FrontPoint> buchner_p2();  // (T, P)

// One of Buchner's sensors and the measures read off its series. P1 sees the impact (level 0.3,
// first peak before T = 3.5, the load after it over T in [3, 5]); P2 sees only the run-up, whose
// load peaks near 0.24 at T = 5.6 (level 0.1, peak before T = 7, mean over T in [4.5, 6.5]).
struct BuchnerSensor {
  const char* name;
  double y;                       // stated height on the right wall [m]
  std::span<const FrontPoint> data;
  double level;                   // impact: P first above this
  double peak_until;              // first peak: the largest P before this T
  double mean_from, mean_to;      // the window of the mean load
};
const BuchnerSensor& buchner_sensor_p1();
const BuchnerSensor& buchner_sensor_p2();

struct PressureFit {
  double rms_dp = 0;                  // RMS of P_sim - P_exp at the experimental times covered
  int points = 0;
  double impact_sim = 0, impact_exp = 0;  // T at which P first exceeds the sensor's level (one sample may do it)
  // T at which the mean of P over the next 0.04 in T (10 ms at H = 0.6 m) first exceeds the level:
  // the load that stays, not a first-contact spike and the rarefaction after it.
  double rise_sim = 0, rise_exp = 0;
  double peak_sim = 0, peak_exp = 0;      // largest P before the sensor's peak_until (P1: the first impact)
  double peak_T_sim = 0, peak_T_exp = 0;  // and when
  // Mean P over the sensor's window (P1: T in [3, 5], the load after the impact); NaN for a run
  // that ended before the window did.
  double mean_sim = 0, mean_exp = 0;
  double lowest_after_impact_sim = 0;     // smallest P from the simulated impact on
};

PressureFit compare_pressure(const BuchnerSensor& sensor, const std::vector<FrontPoint>& simulated);

// A fine published 2D solution of the same tank, to check the load at the wall against something
// this engine did not produce: De Courcy, Rendall, Constantin, Titurus & Cooper (2024),
// "Incompressible delta-SPH via artificial compressibility", CMAME 420:116700, H/400, sensors
// of 8.4 mm on the impact wall centred at y = 6, 30, 60 and 160 mm. Their series as digitised
// by TrixiParticles.jl (validation/dam_break_2d/decourcy_pressure_sensor_P1..P4.csv, commit
// 184e529), reduced here to time means of the piecewise-linear series over T in [3, 4] and [4, 5].
// At y = 0.16 m it reads 0.25 and 0.41, 0.60 of the data over T in [3, 5]: the data's level is not a
// 2D flow's at that height (docs/paper-reproduction.md, "Buchner P1: the sensor height").
struct WallLoadReference {
  double y;                     // sensor centre [m]
  double mean_T3_4, mean_T4_5;  // mean P over T in [3, 4] and [4, 5]
};
std::span<const WallLoadReference> decourcy_wall_load();

// That solution's whole series at its sensor k (0-3: y = 6, 30, 60, 160 mm), sorted by T
// (decourcy_series.cpp, with its provenance).
std::span<const FrontPoint> decourcy_series(std::size_t sensor);

// A wall-load series against that solution on what a designer reads off an impact, at equal T
// and with one measure for both: the mean over T in [3, 5] (time average of the piecewise-linear
// series); the first rise, where P first exceeds 0.3; the first peak, the largest P within 0.3 in T
// of it, and when; the lowest P from the rise on (a negative dip is a wall pulling, not a load);
// the RMS of P_sim - P_ref over the run's samples in T in [2.4, 5]. NaN where a run lacks it (it
// ended early, or never rose).
struct ImpactLoadFit {
  double y = 0;
  double mean_sim = NAN, mean_ref = NAN;
  double rise_T_sim = NAN, rise_T_ref = NAN;
  double peak_sim = NAN, peak_ref = NAN, peak_T_sim = NAN, peak_T_ref = NAN;
  double lowest_sim = NAN;
  double rms = NAN;
};
ImpactLoadFit compare_impact_load(std::size_t sensor, const std::vector<FrontPoint>& simulated);

struct WallLoadComparison {
  double y = 0;
  double sim_T3_4 = 0, sim_T4_5 = 0;  // this run's means over the same windows
  double ref_T3_4 = 0, ref_T4_5 = 0;
};
WallLoadComparison compare_wall_load(const WallLoadReference& reference, const std::vector<FrontPoint>& simulated);

}  // namespace dambreak
