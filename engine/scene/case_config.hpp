#pragma once
// Everything a dam-break case says, as plain values. Field names follow the case JSON
// (api/json/case_json.cpp maps one onto the other); CaseError::field is that JSON pointer.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/geometry/point.hpp"
#include "engine/kernels/kernel_kind.hpp"

namespace dambreak {

enum class IntegratorKind { Beeman, Symplectic };
// Wall particles: dynamic (Crespo et al. 2007), the paper's repulsive line (Monaghan & Kos
// 1999), or modified dynamic (mDBC, English et al. 2022): dynamic layers whose density is
// extrapolated from the fluid at a ghost node mirrored across the wall face, with the wall's
// tangential velocity taken from the fluid (slip) or mirrored (no-slip); or pressure-extrapolated
// dummy particles (Adami, Hu & Adams 2012): layers whose pressure is the fluid's about them plus
// the hydrostatic head, with the fluid's velocity mirrored normal to the face (slip) or whole
// (no-slip).
enum class BoundaryKind { Dynamic, Repulsive, ModifiedSlip, ModifiedNoSlip, AdamiSlip, AdamiNoSlip };
// Every kind but the repulsive line is layers as thick as the kernel support.
inline bool layered_walls(BoundaryKind b) { return b != BoundaryKind::Repulsive; }
inline bool modified_walls(BoundaryKind b) { return b == BoundaryKind::ModifiedSlip || b == BoundaryKind::ModifiedNoSlip; }
// Walls whose state is taken from the fluid before each evaluation (mDBC and Adami's), not
// evolved by continuity: they push and never pull, and their pressure is the fluid's at the wall.
inline bool adami_walls(BoundaryKind b) { return b == BoundaryKind::AdamiSlip || b == BoundaryKind::AdamiNoSlip; }
inline bool walls_from_fluid(BoundaryKind b) { return modified_walls(b) || adami_walls(b); }
enum class DiffusionKind { None, Molteni, Fourtakas };
// The pressure term of the momentum and continuity equations: central (the paper's eqs. 7-8, the
// symmetric mean of the pair's pressures, with the viscous term for dissipation), or the
// linearised Riemann solver of Zhang, Hu & Adams (2017, JCP 335:605) with its low-dissipation
// limiter, whose interface pressure and velocity dissipate in place of the artificial viscosity
// and the density diffusion.
enum class PressureKind { Central, Riemann };
enum class ShiftingKind { None, Fickian };
enum class PairPrecision { Double, Single };  // of the fluid's pair arithmetic (engine/physics/pair_source.hpp)
// Viscous term: Monaghan's artificial viscosity (the paper's eq. 6), laminar viscosity of a
// Newtonian fluid in the form of Lo & Shao (2002) with kinematic viscosity nu, or laminar plus
// the sub-particle-scale turbulence of Dalrymple & Rogers (2006).
enum class ViscosityKind { Artificial, Laminar, LaminarSps };
enum class ReferenceKind { Ritter, Stoker, MartinMoyce, Buchner, HiverSill, SphericTest2 };
// Water that goes over the top of the tank's walls (the tank has no roof): the run stops and says
// so, or the water leaves the run as it leaves a real open tank, and is counted (engine/sim/overtopping.hpp).
enum class OvertoppingKind { Stop, Outflow };

struct Tank {
  double length = 1.0;  // inner length [m]; walls at x = 0 and x = length, floor at y = 0
  double height = 1.0;  // wall height [m]
  // The floor as a polyline from x = 0 to x = length, x increasing (empty: flat at y = 0).
  std::vector<Point> bed;
  double width = 0;  // 3D: inner width [m], side walls at z = 0 and z = width
  OvertoppingKind overtopping = OvertoppingKind::Stop;
};

// Water at rest below a level: the cells of [x_min, x_max] x [0, depth] that lie above the bed
// and outside the obstacles (on a flat floor, the whole rectangle), at rest unless given a velocity.
struct WaterBlock {
  double x_min = 0, x_max = 0;
  double depth = 0;  // height of its surface above y = 0 [m] (the JSON's depth, or level over a bed)
  double vx = 0, vy = 0;  // initial velocity [m/s] (a jet); hydrostatic density either way
  double z_min = 0, z_max = 0;  // 3D: its extent across the tank (both 0: the tank's whole width)
  // Non-empty: the water is this polygon (a layer along a slope), hydrostatic below its upper
  // edge; x_min, x_max and depth are then its bounding box's.
  std::vector<Point> outline;
};

struct Slot {  // a horizontal hole through an obstacle, from face to face
  double y_min = 0, y_max = 0;
};

// A solid: a rectangle standing on y = 0 (with slots through it), or a closed polygon of any
// shape (its vertices in either order; the last joins the first).
struct Obstacle {
  double x_min = 0, width = 0, height = 0;
  std::vector<Slot> slots;     // empty: solid
  std::vector<Point> outline;  // non-empty: a polygon, and the rectangle's fields are unused
  std::string name;            // optional; face sensors may name it
  double z_min = 0, z_max = 0; // 3D: a box across [z_min, z_max] (both 0: the tank's whole width)
  // A plate along an open polyline (the JSON's "polyline" and "thickness"): `outline` is then its
  // plate_outline (engine/geometry/polygon.hpp), kept with the line it was made from for the echo.
  std::vector<Point> polyline;
  double thickness = 0;
  bool polygon() const { return !outline.empty(); }
};

struct Gate {  // lifted at constant speed from the reservoir's downstream edge (absent: removed at t = 0)
  double lift_speed = 0;  // [m/s]
};

// The water's particles at the start: the square lattice, or that lattice relaxed against walls
// that cross it (engine/scene/fill_relaxation.hpp), in 2D on walls of layers.
enum class PackingKind { Lattice, Relaxed };

struct Resolution {
  double dx = 0.01;        // particle spacing [m]
  double h_over_dx = 1.4;  // smoothing length h = h_over_dx * dx (paper's Table 1: 0.007 / 0.005)
  PackingKind packing = PackingKind::Lattice;
};

struct Physics {
  double rho0 = 1000;            // reference density [kg/m^3]
  double gravity = 9.81;         // [m/s^2], pointing -y
  std::optional<double> c0;      // sound speed [m/s]; default sqrt(200 g H) (paper, sec. 2.4)
  double gamma = 7;              // Tait exponent (paper eq. 11)
  ViscosityKind viscosity = ViscosityKind::Artificial;
  double alpha = 0.1;            // Monaghan viscosity (paper eq. 6), artificial only
  double beta = 0.0;
  double nu = 1e-6;              // kinematic viscosity [m^2/s], laminar only (water at 20 C)
  double manning_n = 0;          // bed resistance, Manning's n [s m^-1/3] (bed_friction.hpp); 0: none
};

struct Schemes {
  KernelKind kernel = KernelKind::WendlandC2;
  IntegratorKind integrator = IntegratorKind::Beeman;
  BoundaryKind boundary = BoundaryKind::Dynamic;
  int shepard_every = 30;  // 0: never
  DiffusionKind diffusion = DiffusionKind::None;
  double delta = 0.1;      // density-diffusion coefficient
  PressureKind pressure = PressureKind::Central;
  ShiftingKind shifting = ShiftingKind::None;  // particle shifting after each step (particle_shifting.hpp)
  // Single: the fluid's pair sums in float (pair_source.hpp), as DualSPHysics computes its pair terms;
  // the protocol errors move by under 1 % against double, and the paper case runs faster
  // (measured: docs/performance.md).
  PairPrecision pair_precision = PairPrecision::Single;
};

struct TimeControl {
  double end = 1.0;  // simulated time [s]
  double cfl = 0.2;  // Courant number on the Monaghan & Kos (1999) step limits
};

struct Schedule {  // when an observable is sampled: every `every` seconds, or at listed times
  double every = 0;
  std::vector<double> times;
};

struct FrontOutput { Schedule when; };
struct GaugeOutput {  // water depth on vertical lines: at each x (3D: at each (x, z))
  std::vector<double> x;
  Schedule when;
  std::vector<double> z = {};  // 3D: one a gauge
};
struct ProbePoint { double x = 0, y = 0; };
struct ProbeOutput { std::vector<ProbePoint> points; Schedule when; };
struct FrameOutput { Schedule when; std::vector<std::string> fields; };
struct EnergyOutput { Schedule when; };
enum class WallSide { Left, Right };
struct SplashOutput { double x_min = 0, x_max = 0; Schedule when; };     // highest water in an x window
struct RunupOutput { WallSide wall = WallSide::Right; double distance = 0; Schedule when; };  // highest water near a wall
// Where a wall-pressure sensor reads: on the wall face, the fluid's pressure extrapolated to it
// with the hydrostatic head (Adami et al. 2012, eq. 27; any kind of wall), or at a point 2h into
// the water, the Shepard mean of the fluid's pressure there.
enum class SensorPlacement { Face, Inside };
// Unless a case says: on the face where the walls are taken from the fluid (mDBC, Adami), whose
// water touches the face; 2h inside on dynamic and repulsive walls, whose gap leaves the face
// nearly dry (Buchner at dx 0.01 m with dynamic walls: the face read 36-52 % under the converged
// 2D load over T in [3, 5], the inside point 13-15 % under at 6-60 mm; docs/impact-loads.md).
struct WallPressureOutput {  // pressure sensors up a wall
  WallSide wall = WallSide::Right;
  std::vector<double> y;     // sensor centres [m]
  Schedule when;
  double diameter = 0;       // sensor face [m]; 0: a point
  double cutoff_hz = 0;      // > 0: also serve the series low-passed at this frequency (needs `every`)
  std::optional<SensorPlacement> placement;  // absent: default_sensor_placement of the case's walls
};
struct CavityOutput { Schedule when; };                                  // enclosed air
// A pressure sensor on any face water touches (in 3D: of the tank or a box obstacle): at a point on it (the nearest point of a face is
// taken, which must lie within half a spacing), or a distance along an edge of the bed (edge k
// runs from bed point k to k + 1; edge 0 of a flat floor is the floor) or of an obstacle's polygon
// (from vertex k to k + 1, in the order given). It reads the load normal to the face: the fluid's
// pressure, on the face or 2h into the water along its normal, as wall_pressure's placements.
struct FaceSensorSpot {
  std::optional<Point> point;
  int obstacle = -1;  // with edge: -1 the bed, else the obstacle's index
  int edge = -1;
  double distance = 0;  // [m] along the edge from its first vertex
  std::string obstacle_name;  // or the obstacle by its name
  std::optional<double> z;    // 3D: the point's z (a 3D sensor is a point [x, y, z] on a face)
};
struct FacePressureOutput {
  std::vector<FaceSensorSpot> sensors;
  Schedule when;
  double diameter = 0;  // sensor face along the face [m]; 0: a point
  std::optional<SensorPlacement> placement;
};

struct Outputs {
  std::optional<SplashOutput> splash;
  std::optional<RunupOutput> runup;
  std::optional<WallPressureOutput> wall_pressure;
  std::optional<CavityOutput> cavities;
  std::optional<FacePressureOutput> face_pressure;
  std::optional<FrontOutput> front;
  std::optional<GaugeOutput> gauges;
  std::optional<ProbeOutput> probes;
  std::optional<FrameOutput> frames;
  std::optional<EnergyOutput> energy;
};

struct Validation {  // compare against a closed form or an experiment
  ReferenceKind reference = ReferenceKind::Ritter;
  std::vector<double> times;      // closed forms: depth profiles compared at these times
  double x_min = 0, x_max = 0;    // closed forms: compared region
  double sensor_y = 0.16;         // Buchner: height of the sensor compared with the data [m]
};

struct Guard {
  double density_min = 0.7, density_max = 1.3;  // band, as a multiple of rho0
  double dt_floor_ratio = 1e-3;                 // stop if dt < ratio * the initial acoustic step
  double energy_growth = 0.02;                  // stop if E - W_walls exceeds E(0) by this fraction
};

struct CaseConfig {
  std::string name = "case";
  int dimension = 2;  // 2: a vertical slice (per metre of width); 3: a box tank of tank.width
  Tank tank;
  std::vector<WaterBlock> water;
  std::vector<Obstacle> obstacles;
  std::optional<Gate> gate;
  Resolution resolution;
  Physics physics;
  Schemes schemes;
  TimeControl time;
  Outputs outputs;
  std::optional<Validation> validation;
  Guard guard;
};

// A case that cannot run, with the JSON pointer of the field at fault.
struct CaseError : std::invalid_argument {
  std::string field;
  CaseError(std::string field_pointer, const std::string& what)
      : std::invalid_argument(what), field(std::move(field_pointer)) {}
};

// Where a wall-pressure sensor sits: on the face, or 2h into the water from it (its kernel then
// just reaches the wall, and it does not sit on the first fluid layer, which dynamic and
// repulsive walls leave rarefied). Dynamic walls' own pressure is never read: their density
// ratchets up (Buchner at dx = 0.02 m, RMS error of P1 2.4 with it in the sum).
double wall_sensor_x(const CaseConfig& config, WallSide wall, SensorPlacement placement);
SensorPlacement default_sensor_placement(BoundaryKind walls);

// The most entries each list of a case may hold: enough for any study, bounded so that one
// request cannot ask for unbounded memory or work (40,000 gauges once took 500 MB). docs/service.md
// lists them by these names.
struct CountLimits {
  static constexpr std::size_t max_water_blocks = 16;
  static constexpr std::size_t max_obstacles = 16;
  static constexpr std::size_t max_slots = 32;                   // per obstacle
  static constexpr std::size_t max_outline_points = 1000;        // per polygon, and in the bed
  // In the bed and every polygon together: finding the wet faces cuts each edge by every other.
  static constexpr std::size_t max_scene_points = 2000;
  static constexpr std::size_t max_gauges = 256;
  static constexpr std::size_t max_probe_points = 256;
  static constexpr std::size_t max_wall_pressure_heights = 64;
  static constexpr std::size_t max_face_sensors = 64;
  static constexpr std::size_t max_sample_times = 10000;         // per listed schedule
  static constexpr std::size_t max_validation_times = 64;
  static constexpr std::size_t max_frame_fields = 8;             // each field once (8 in 3D, with z and vz)
};

// Throws CaseError naming the first field that makes the case impossible, or that asks for
// more than CountLimits allows, or for samples closer together than the time step can follow.
void validate_case(const CaseConfig& config);

// Derived quantities every part agrees on.
double smoothing_length(const CaseConfig& config);
// Fluid particles the water blocks will hold: each block's width and depth in spacings, rounded.
double fluid_particle_count(const CaseConfig& config);
// The largest time step the acoustic limit allows, CFL h / c0 (Monaghan & Kos 1999): no step is
// longer, so no sampling can be finer than this.
double acoustic_time_step(const CaseConfig& config);
double highest_water_level(const CaseConfig& config);
// Whether the scene needs the builder of any geometry (a bed, or a polygon obstacle); a scene of
// rectangles on a flat floor keeps the lattice builder and its particles to the last bit.
bool shaped_geometry(const CaseConfig& config);
double sound_speed(const CaseConfig& config);
// The reservoir: the deepest block (the first of equal depths). Throws if there is no water.
const WaterBlock& reservoir(const CaseConfig& config);

}  // namespace dambreak
