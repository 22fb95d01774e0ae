#pragma once
// The dam break over a triangular bottom sill (Hiver 2000, EU CADAM; set up as in Zhou, Causon,
// Mingham & Ingram 2004, J. Hydraul. Eng. 130(4):332): a 38 m flume closed at both ends, 0.75 m of
// still water behind a gate at x = 15.5 m, a symmetric sill 0.4 m high from x = 25.5 to 31.5 m, a
// still pool beyond it with its surface at 0.15 m. Water depth above the local bed at four gauges,
// digitised from published plots (../shared/reference/, README there): not the original records.
#include <span>
#include <vector>

#include "engine/reference/gauge_fit.hpp"

namespace dambreak {

std::span<const DepthGauge> hiver_sill_gauges();  // G4, G10, G13, G20
inline constexpr double kHiverSillUntil = 40.0;  // [s]: the curves span the first 40 s

}  // namespace dambreak
