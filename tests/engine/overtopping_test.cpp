// Water over the top of an open tank's walls (engine/sim/overtopping.hpp): taken out of the run
// only once it is beyond a wall above the walls' top, with its mass and energy counted; a run
// that would stop there instead goes on, its mass and energy balanced.
#include <gtest/gtest.h>

#include <numeric>

#include "engine/sim/overtopping.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak {
namespace {

constexpr double kDx = 0.01;

CaseConfig open_tank(int dimension) {
  CaseConfig c;
  c.dimension = dimension;
  c.tank = {0.6, 0.15};
  if (dimension == 3) c.tank.width = 0.1;
  c.resolution.dx = kDx;
  c.tank.overtopping = OvertoppingKind::Outflow;
  return c;
}

struct Placed {
  Point3 at;
  bool over;  // beyond a wall above its top: must leave
};

// The particles, with velocities and densities of their own and an integrator field that must
// stay with them.
ParticleStore store_of(int dimension, const std::vector<Placed>& ps) {
  ParticleStore s(dimension);
  std::vector<NewParticle> qs;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    NewParticle q{ps[k].at.x, ps[k].at.y, 1000.0 + static_cast<double>(k), 0.1 + 0.01 * static_cast<double>(k)};
    q.z = ps[k].at.z, q.vx = 0.3 * static_cast<double>(k), q.vy = -0.2, q.vz = 0.1;
    qs.push_back(q);
  }
  s.assign(qs);
  s.add_field();
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.size()); ++i) s.extra[0][i] = 7.0 * static_cast<double>(i);
  return s;
}

void expect_removed_as_placed(const CaseConfig& c, const std::vector<Placed>& ps) {
  ParticleStore s = store_of(c.dimension, ps);
  const TaitEos eos{c.physics.rho0, 20.0, c.physics.gamma};
  const EnergySample before = fluid_energy(s, eos, c.physics.gravity, 0);
  const double mass_before = s.mass.sum();
  const Overtopping::Outcome o = Overtopping(c).remove(s, eos);

  std::vector<std::int32_t> kept;
  std::size_t over = 0;
  for (std::size_t k = 0; k < ps.size(); ++k) (ps[k].over ? ++over : (kept.push_back(static_cast<std::int32_t>(k)), 0));
  ASSERT_EQ(o.removed, over);
  ASSERT_EQ(s.id, kept);  // the others, in their order
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.size()); ++i) {  // every field moved with its particle
    const double k = static_cast<double>(s.id[static_cast<std::size_t>(i)]);
    EXPECT_EQ(s.x[i], ps[static_cast<std::size_t>(k)].at.x);
    EXPECT_EQ(s.rho[i], 1000.0 + k);
    EXPECT_EQ(s.vx[i], 0.3 * k);
    EXPECT_EQ(s.extra[0][i], 7.0 * k);
    if (c.dimension == 3) EXPECT_EQ(s.z[i], ps[static_cast<std::size_t>(k)].at.z);
  }
  EXPECT_NEAR(o.mass, mass_before - s.mass.sum(), 1e-12);
  const EnergySample after = fluid_energy(s, eos, c.physics.gravity, 0);
  EXPECT_NEAR(o.energy.kinetic, before.kinetic - after.kinetic, 1e-12);
  EXPECT_NEAR(o.energy.potential, before.potential - after.potential, 1e-12);
  EXPECT_NEAR(o.energy.internal, before.internal - after.internal, 1e-9);
}

TEST(Overtopping, TakesOutWaterBeyondAWallAboveItsTopOnly) {
  const CaseConfig c = open_tank(2);
  const double top = c.tank.height, L = c.tank.length, past = 0.51 * kDx;  // the guard calls it out past half a spacing
  expect_removed_as_placed(c, {{{0.3, 0.05, 0}, false},
                               {{0.3, top + 0.2, 0}, false},         // above the top inside the tank: falls back
                               {{L + past, top + 0.01, 0}, true},    // over the right wall
                               {{L - 0.4 * kDx, top + 0.01, 0}, false},  // still above the tank's own floor
                               {{-past, top + 0.3, 0}, true},        // over the left wall
                               {{L + past, top - 0.01, 0}, false},   // through the wall, not over it: the guard's to report
                               {{0.5, 0.1, 0}, false}});
}

TEST(Overtopping, TakesOutWaterOverASideWallIn3D) {
  const CaseConfig c = open_tank(3);
  const double top = c.tank.height, W = c.tank.width, past = 0.51 * kDx;
  expect_removed_as_placed(c, {{{0.3, 0.05, 0.05}, false},
                               {{0.3, top + 0.05, W + past}, true},  // over the side wall z = width
                               {{0.3, top + 0.05, -past}, true},     // and z = 0
                               {{0.3, top + 0.05, W - 0.4 * kDx}, false},
                               {{0.3, top - 0.05, W + past}, false},
                               {{c.tank.length + past, top + 0.05, 0.05}, true}});
}

// A block of water thrown at 2 m/s against the end wall of a tank whose walls stand 0.05 m above
// it: the jet up the wall goes over its top.
CaseConfig thrown_block(OvertoppingKind overtopping) {
  CaseConfig c = open_tank(2);
  c.tank.overtopping = overtopping;
  c.water = {{0.02, 0.22, 0.1}};
  c.water[0].vx = 2.0;
  c.resolution.dx = 0.005;  // coarser, the jet is too thick to leave the wall
  c.time.end = 0.6;
  c.outputs.energy = EnergyOutput{Schedule{0.01, {}}};
  c.outputs.frames = FrameOutput{Schedule{0.1, {}}, {"x", "y"}};
  return c;
}

TEST(Overtopping, ARunThatWouldStopLetsTheWaterOutAndBalancesMassAndEnergy) {
  const RunResult stopped = Simulation(thrown_block(OvertoppingKind::Stop)).run();
  ASSERT_EQ(stopped.status, RunStatus::Failed);
  EXPECT_NE(stopped.message.find("over the top of the tank's walls"), std::string::npos) << stopped.message;
  EXPECT_NE(stopped.message.find("tank.overtopping"), std::string::npos) << stopped.message;  // it says how to let it out
  EXPECT_FALSE(stopped.stats.overtopped);

  Simulation sim(thrown_block(OvertoppingKind::Outflow));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.stats.overtopped);
  const RunStats::Overtopped& o = *r.stats.overtopped;
  const std::size_t start = r.stats.fluid_particles;
  EXPECT_GT(o.particles, 20u);
  EXPECT_LT(o.particles, start / 2);
  EXPECT_EQ(r.stats.particles_lost, 0u);
  EXPECT_EQ(sim.fluid().size(), start - o.particles);
  EXPECT_EQ(r.frames.back().values.front().size(), start - o.particles);  // frames hold the water still in the run
  // Up to the first particle over the top both runs took the same steps.
  EXPECT_NEAR(o.first_t, stopped.stats.simulated_time, 1e-12);
  // Mass: what left and what stayed make the start.
  const double rho0 = thrown_block(OvertoppingKind::Outflow).physics.rho0;
  const double start_mass = Simulation(thrown_block(OvertoppingKind::Outflow)).fluid().mass.sum();
  EXPECT_NEAR(o.volume * rho0 + sim.fluid().mass.sum(), start_mass, 1e-12 * start_mass);
  // Energy: E(t) = E(0) + W_walls - E_out - dissipated, the dissipation never negative, and the
  // water that left took a share of the energy.
  ASSERT_TRUE(r.energy);
  const EnergySeries& e = *r.energy;
  const EnergySample& last = e.samples.back();
  EXPECT_GT(last.outflow, 0.02 * e.initial_total);
  for (const EnergySample& s : e.samples) EXPECT_GE(e.initial_total + s.wall_work - s.outflow - s.total(), -1e-6 * e.initial_total) << s.t;
}

}  // namespace
}  // namespace dambreak
