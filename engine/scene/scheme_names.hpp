#pragma once
// Name <-> variant tables. The names are exactly the strings the case JSON accepts, so the API
// parses and prints through these and nowhere else.
#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "engine/scene/case_config.hpp"

namespace dambreak {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, E>, N>;

inline constexpr NameTable<KernelKind, 2> kKernelNames{{{"wendland-c2", KernelKind::WendlandC2}, {"cubic-spline", KernelKind::CubicSpline}}};
inline constexpr NameTable<IntegratorKind, 2> kIntegratorNames{{{"beeman", IntegratorKind::Beeman}, {"symplectic", IntegratorKind::Symplectic}}};
inline constexpr NameTable<BoundaryKind, 6> kBoundaryNames{{{"dynamic", BoundaryKind::Dynamic},
                                                            {"repulsive", BoundaryKind::Repulsive},
                                                            {"mdbc-slip", BoundaryKind::ModifiedSlip},
                                                            {"mdbc-no-slip", BoundaryKind::ModifiedNoSlip},
                                                            {"adami-slip", BoundaryKind::AdamiSlip},
                                                            {"adami-no-slip", BoundaryKind::AdamiNoSlip}}};
inline constexpr NameTable<DiffusionKind, 3> kDiffusionNames{
    {{"none", DiffusionKind::None}, {"molteni", DiffusionKind::Molteni}, {"fourtakas", DiffusionKind::Fourtakas}}};
inline constexpr NameTable<PressureKind, 2> kPressureNames{{{"central", PressureKind::Central}, {"riemann", PressureKind::Riemann}}};
inline constexpr NameTable<ShiftingKind, 2> kShiftingNames{{{"none", ShiftingKind::None}, {"fickian", ShiftingKind::Fickian}}};
inline constexpr NameTable<PairPrecision, 2> kPairPrecisionNames{{{"double", PairPrecision::Double}, {"single", PairPrecision::Single}}};
inline constexpr NameTable<ViscosityKind, 3> kViscosityNames{
    {{"artificial", ViscosityKind::Artificial}, {"laminar", ViscosityKind::Laminar}, {"laminar-sps", ViscosityKind::LaminarSps}}};
inline constexpr NameTable<ReferenceKind, 6> kReferenceNames{{{"ritter", ReferenceKind::Ritter},
                                                              {"stoker", ReferenceKind::Stoker},
                                                              {"martin-moyce", ReferenceKind::MartinMoyce},
                                                              {"buchner", ReferenceKind::Buchner},
                                                              {"hiver-sill", ReferenceKind::HiverSill},
                                                              {"spheric-test2", ReferenceKind::SphericTest2}}};

inline constexpr NameTable<OvertoppingKind, 2> kOvertoppingNames{{{"stop", OvertoppingKind::Stop}, {"outflow", OvertoppingKind::Outflow}}};

inline constexpr NameTable<PackingKind, 2> kPackingNames{{{"lattice", PackingKind::Lattice}, {"relaxed", PackingKind::Relaxed}}};

inline constexpr NameTable<SensorPlacement, 2> kSensorPlacementNames{{{"face", SensorPlacement::Face}, {"inside", SensorPlacement::Inside}}};

template <class E, std::size_t N>
constexpr std::optional<E> from_name(const NameTable<E, N>& table, std::string_view name) {
  for (const auto& [n, e] : table)
    if (n == name) return e;
  return std::nullopt;
}
template <class E, std::size_t N>
constexpr std::string_view to_name(const NameTable<E, N>& table, E value) {
  for (const auto& [n, e] : table)
    if (e == value) return n;
  return "?";
}

}  // namespace dambreak
