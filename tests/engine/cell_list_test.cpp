// Cell-linked list against brute force on random points.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "engine/neighbours/cell_list.hpp"
#include "engine/neighbours/lane_chunks.hpp"
#include "engine/parallel/threads.hpp"

namespace dambreak {
namespace {

ParticleStore random_points(int n, double size, unsigned seed) {
  ParticleStore s;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.1 * size, 1.1 * size);  // some outside the grid: clamped cells
  for (int i = 0; i < n; ++i) s.add(u(gen), u(gen), 1000, 1);
  return s;
}

using Pairs = std::set<std::pair<int, int>>;

Pairs brute_force(const ParticleStore& s, double radius) {
  Pairs pairs;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
      if (dx * dx + dy * dy < radius * radius) pairs.insert(std::minmax(s.id[i], s.id[j]));
    }
  return pairs;
}

void expect_every_pair_once(ParticleStore s, double radius) {
  const Pairs expected = brute_force(s, radius);
  CellList cells(CellGrid::covering(0, 0, 1, 1, radius));
  cells.rebuild(s);
  Pairs found;
  std::size_t visits = 0;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(s.size()); ++i)
    cells.for_each_forward_range(i, s.x[i], s.y[i], [&](IndexRange r) {
      for (std::int32_t j = r.begin; j < r.end; ++j) {
        const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
        if (dx * dx + dy * dy < radius * radius) found.insert(std::minmax(s.id[i], s.id[j])), ++visits;
      }
    });
  EXPECT_EQ(found, expected);
  EXPECT_EQ(visits, expected.size());  // no pair twice
  EXPECT_GT(expected.size(), 1000u);
}

// Points in a band of a tall grid's rows, as water in the paper's 2 m tank: the list indexes only
// the band's rows.
ParticleStore banded_points(int n, double y_lo, double y_hi, unsigned seed) {
  ParticleStore s;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(0, 1), uy(y_lo, y_hi);
  for (int i = 0; i < n; ++i) s.add(ux(gen), uy(gen), 1000, 1);
  return s;
}

TEST(CellList, ForwardRangesVisitEveryPairOnce) {
  expect_every_pair_once(random_points(3000, 1.0, 7), 0.07);
  expect_every_pair_once(banded_points(3000, 0.31, 0.52, 8), 0.03);
}

// Every probe's neighbours within the radius, against brute force; probes beyond the grid too.
void expect_all_neighbours_found(ParticleStore s, double radius, CellList::Density density) {
  CellList cells(CellGrid::covering(0, 0, 1, 1, radius), density);
  cells.rebuild(s);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-0.1, 1.1);  // some beyond the grid, in its clamped border cells
  for (int probe = 0; probe < 2000; ++probe) {
    const double px = u(gen), py = u(gen);
    std::set<int> expected, found;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (std::hypot(px - s.x[j], py - s.y[j]) < radius) expected.insert(s.id[j]);
    cells.for_each_neighbour_range(px, py, [&](IndexRange r) {
      for (std::int32_t j = r.begin; j < r.end; ++j)
        if (std::hypot(px - s.x[j], py - s.y[j]) < radius) found.insert(s.id[j]);
    });
    EXPECT_EQ(found, expected) << "probe (" << px << ", " << py << ")";
  }
}

TEST(CellList, FullRangesFindAllNeighboursOfAPoint) {
  expect_all_neighbours_found(random_points(2000, 1.0, 11), 0.05, CellList::Density::Dense);
  expect_all_neighbours_found(banded_points(2000, 0.31, 0.52, 12), 0.05, CellList::Density::Dense);
  expect_all_neighbours_found(ParticleStore{}, 0.05, CellList::Density::Dense);  // none: nothing found anywhere
}

TEST(CellList, RowsOfAListInABandOfTheGrid) {
  ParticleStore s = banded_points(500, 0.31, 0.52, 13);
  const double radius = 0.1;  // rows [0.3, 0.4), [0.4, 0.5), [0.5, 0.6)
  CellList cells(CellGrid::covering(0, 0, 1, 1, radius));
  EXPECT_EQ(cells.rows(0, 9).end, 0);  // never built: no particles
  cells.rebuild(s);
  auto count = [&](double lo, double hi) { return static_cast<std::int32_t>(((s.y >= lo) && (s.y < hi)).count()); };
  EXPECT_EQ(cells.rows(0, 9).begin, 0);
  EXPECT_EQ(cells.rows(0, 9).end, 500);
  EXPECT_EQ(cells.rows(-5, 2).end - cells.rows(-5, 2).begin, 0);
  EXPECT_EQ(cells.rows(4, 4).end - cells.rows(4, 4).begin, count(0.4, 0.5));
  EXPECT_EQ(cells.rows(5, 12).end - cells.rows(5, 12).begin, count(0.5, 0.6));
  EXPECT_EQ(cells.rows(6, 12).end - cells.rows(6, 12).begin, 0);
  for (std::int32_t i = 0; i < 500; ++i) EXPECT_EQ(cells.row_of(i), static_cast<int>(s.y[i] / radius)) << i;
}

// A sparse list ends the search at once from cells out of every particle's reach: the lines of a
// tank's walls, one of them beyond the grid (clamped into its border cells), and a few strays.
TEST(CellList, SparseListFindsAllNeighboursOfAPoint) {
  ParticleStore walls;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    walls.add(t, 0.02, 1000, 1), walls.add(0.3, t, 1000, 1), walls.add(1.05, t, 1000, 1);
  }
  for (const auto& [x, y] : {std::pair{0.7, 0.7}, {0.71, 0.52}, {-0.05, 1.08}}) walls.add(x, y, 1000, 1);
  for (const double radius : {0.05, 0.013}) expect_all_neighbours_found(walls, radius, CellList::Density::Sparse);
  expect_all_neighbours_found(banded_points(300, 0.31, 0.52, 14), 0.05, CellList::Density::Sparse);  // only a band's rows indexed
}

// Positions beyond the grid, infinite or not a number (a run about to be stopped by its guard)
// land in the border cells, never outside the grid.
TEST(CellGrid, ClampsEveryPositionIntoTheGrid) {
  const CellGrid g = CellGrid::covering(0, 0, 1, 0.5, 0.1);  // 40 columns, 5 rows
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(g.column(0.0), 0);
  EXPECT_EQ(g.column(0.026), 1);
  EXPECT_EQ(g.column(0.999), 39);
  EXPECT_EQ(g.row(0.31), 3);
  for (const double beyond : {1.0, 7.0, inf}) EXPECT_EQ(g.column(beyond), g.nx - 1) << beyond;
  for (const double before : {-0.01, -7.0, -inf, nan}) EXPECT_EQ(g.column(before), 0) << before;
  EXPECT_EQ(g.row(nan), 0);
  EXPECT_EQ(g.row(inf), g.ny - 1);
  EXPECT_EQ(g.cell(nan, nan), 0);
}

// permute() moves only the particles that change place, run by run, when they move in few runs,
// the whole store otherwise: either way new index k holds old index order[k] in every field but
// the stale ones. On teams of 1 to 3 threads too, with enough particles for a team (the fields
// then move in parallel), and orders with runs where a team's stretches meet and with a part
// reversed among few moves (runs of one: the store gathered).
void expect_permutes(ThreadTeam& team, int n, const std::vector<std::int32_t>& order, const std::string& where) {
  ParticleStore s = random_points(n, 1.0, 11);
  const std::size_t extra = s.add_field();
  for (int i = 0; i < n; ++i) s.vx[i] = 10.0 * i + 1, s.extra[extra][i] = -i, s.p[i] = 7.0 * i;
  const ParticleStore before = s;
  Field* const stale[] = {&s.p};
  s.permute(order, stale, &team);
  for (int k = 0; k < n; ++k) {
    const int was = order[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.id[static_cast<std::size_t>(k)], before.id[static_cast<std::size_t>(was)]) << where << ", " << k;
    ASSERT_EQ(s.x[k], before.x[was]) << where << ", " << k;
    ASSERT_EQ(s.vx[k], 10.0 * was + 1) << where << ", " << k;
    ASSERT_EQ(s.extra[extra][k], -was) << where << ", " << k;
    ASSERT_EQ(s.p[k], 7.0 * k) << where << ", " << k;  // stale: left in place
  }
}

TEST(ParticleStore, PermuteMovesEveryFieldWhetherFewOrManyParticlesMove) {
  for (const int threads : {1, 2, 3}) {
    ThreadTeam team(threads);
    for (const int n : {400, 3 * static_cast<int>(kParallelMin)}) {
      std::vector<std::int32_t> identity(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) identity[static_cast<std::size_t>(k)] = k;
      std::vector<std::int32_t> few = identity, shifted = identity, reversed = identity, across = identity, one_gathered = identity;
      std::rotate(few.begin() + 100, few.begin() + 101, few.begin() + 120);  // 20 move: one particle 19 places on
      std::swap(few[300], few[310]);
      std::rotate(shifted.begin() + 10, shifted.begin() + 11, shifted.end() - 10);  // all but 20 move, in two runs
      std::rotate(shifted.end() - 10, shifted.end() - 3, shifted.end());            // 10 more, in two runs
      std::reverse(reversed.begin(), reversed.end());                                // runs of one: gathered
      for (const int third : {1, 2})  // runs across where three threads' stretches meet, both ways
        std::rotate(across.begin() + n * third / 3 - 40, across.begin() + n * third / 3 + (third == 1 ? 25 : -25), across.begin() + n * third / 3 + 40);
      std::reverse(one_gathered.begin() + 5, one_gathered.begin() + n / 4);  // a quarter reversed, among two moves
      std::swap(one_gathered[n - 7], one_gathered[n - 2]);
      const std::pair<const char*, const std::vector<std::int32_t>*> orders[] = {
          {"few", &few}, {"shifted", &shifted}, {"reversed", &reversed}, {"across", &across}, {"one gathered", &one_gathered}};
      for (const auto& [name, order] : orders)
        expect_permutes(team, n, *order, std::string(name) + ", " + std::to_string(n) + " particles, " + std::to_string(threads) + " threads");
    }
  }
}

TEST(CellList, RebuildKeepsFieldsTogether) {
  ParticleStore s = random_points(500, 1.0, 5);
  for (std::size_t i = 0; i < s.size(); ++i) s.vx[i] = 10.0 * s.id[i] + 1;  // a field tied to the id
  const std::size_t extra = s.add_field();
  for (std::size_t i = 0; i < s.size(); ++i) s.extra[extra][i] = -s.id[i];
  CellList cells(CellGrid::covering(0, 0, 1, 1, 0.1));
  cells.rebuild(s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.vx[i], 10.0 * s.id[i] + 1);
    EXPECT_EQ(s.extra[extra][i], -s.id[i]);
  }
  // Sorted: cell keys never decrease along the store.
  for (std::size_t i = 1; i < s.size(); ++i)
    EXPECT_LE(cells.grid().cell(s.x[i - 1], s.y[i - 1]), cells.grid().cell(s.x[i], s.y[i]));
}

// The sort, its keys found by the team (enough particles for one), against std::stable_sort of
// the keys, on 1, 2 and 3 threads: a first sort from random order, then re-sorts after small
// moves of all, jumps of a few (the time step's case: about 48 of the paper case's 8,000 particles
// change cell an evaluation; only they are sorted and merged in), large moves and the store
// shuffled behind the list's back. Each time the index is the one a new list builds.

TEST(CellList, RebuildOnATeamSortsAsAStableSortDoes) {
  for (const int threads : {1, 2, 3}) {
    ThreadTeam team(threads);
    ParticleStore s = random_points(3 * static_cast<int>(kParallelMin), 1.0, 31);
    const std::size_t tag = s.add_field();  // a field tied to the id: each particle's fields move together
    for (std::size_t i = 0; i < s.size(); ++i) s.extra[tag][i] = 3.0 * s.id[i] + 0.5, s.vx[i] = -2.0 * s.id[i];
    const CellGrid grid = CellGrid::covering(0, 0, 1, 1, 0.03);
    CellList cells(grid);
    std::mt19937 rng(37);
    // Moves of every particle (a standard deviation, against columns 0.0075 wide: far more than
    // one particle in 48 changes cell, so counting-sorted), and jumps of a few (kJump): the first
    // row's, two every kParallelMin particles, 1 % at random and one from the store's end to its
    // start. A jump after moves (a tenth of the points lie in the first row, some below the grid:
    // 1,436 and 1,325 of 12,288 movers) is counting-sorted too, and so is the shuffle (all move);
    // the jump after a jump and the last one (139 and 142 movers, the first row emptied before)
    // are under the one in 48 up to which only the movers are placed, and change the rows indexed
    // (the last particle refills the emptied lowest row).
    constexpr double kJump = -1.0, kShuffle = -2.0;
    std::uniform_real_distribution<double> anywhere(0.0, 1.0);
    for (const double move : {0.0, 0.002, 0.002, kJump, kJump, 0.3, kJump, kShuffle, kJump}) {
      if (move > 0) {
        std::normal_distribution<double> step(0.0, move);
        for (std::size_t i = 0; i < s.size(); ++i) s.x[i] += step(rng), s.y[i] += step(rng);
      }
      if (move == kJump)
        for (std::size_t i = 0; i < s.size(); ++i)
          if (s.y[i] < grid.size || i + 1 == s.size() || i % kParallelMin < 2 || anywhere(rng) < 0.01) {
            // the first row's to the last row, the last particle to the first cell
            const bool to_first = i + 1 == s.size();
            s.x[i] = to_first ? 1e-4 : anywhere(rng), s.y[i] = to_first ? 1e-4 : s.y[i] < grid.size ? 0.999 : anywhere(rng);
          }
      std::vector<std::int32_t> expected(s.size());
      for (std::size_t i = 0; i < s.size(); ++i) expected[i] = static_cast<std::int32_t>(i);
      if (move == kShuffle) {
        std::shuffle(expected.begin(), expected.end(), rng);
        s.permute(expected);
        std::iota(expected.begin(), expected.end(), 0);
      }
      ParticleStore copy = s;
      CellList fresh(grid);
      fresh.rebuild(copy);
      std::stable_sort(expected.begin(), expected.end(), [&](std::int32_t a, std::int32_t b) {
        return grid.cell(s.x[a], s.y[a]) < grid.cell(s.x[b], s.y[b]);
      });
      for (std::int32_t& k : expected) k = s.id[static_cast<std::size_t>(k)];
      cells.rebuild(s, {}, &team);
      const std::string where = std::to_string(threads) + " threads, moves of " + std::to_string(move) + " (-1: a few jump, -2: shuffled)";
      ASSERT_EQ(s.id, expected) << where;
      ASSERT_EQ(copy.id, expected) << where;
      // Every field moved with its particle (on a team, the re-sort moves the fields, not the ids,
      // in parallel and partly in place).
      for (std::size_t i = 0; i < s.size(); ++i) {
        ASSERT_EQ(s.x[i], copy.x[i]) << where << ", " << i;
        ASSERT_EQ(s.y[i], copy.y[i]) << where << ", " << i;
        ASSERT_EQ(s.vx[i], -2.0 * s.id[i]) << where << ", " << i;
        ASSERT_EQ(s.extra[tag][i], 3.0 * s.id[i] + 0.5) << where << ", " << i;
      }
      // The same ranges as the new list's: every particle's forward stencil and every probe's.
      auto ranges = [&](const CellList& list, double x, double y) {
        std::vector<std::pair<std::int32_t, std::int32_t>> found;
        list.for_each_neighbour_range(x, y, [&](IndexRange r) { found.emplace_back(r.begin, r.end); });
        return found;
      };
      for (std::int32_t i = 0; i < static_cast<std::int32_t>(s.size()); i += 7) {
        const auto a = cells.forward_ranges(i, s.x[i], s.y[i]), b = fresh.forward_ranges(i, s.x[i], s.y[i]);
        ASSERT_EQ(std::tie(a.row.begin, a.row.end, a.above.begin, a.above.end), std::tie(b.row.begin, b.row.end, b.above.begin, b.above.end)) << where;
        ASSERT_EQ(ranges(cells, s.x[i], s.y[i]), ranges(fresh, s.x[i], s.y[i])) << where << ", particle " << i;
      }
      for (double x = -0.05; x < 1.05; x += 0.011)
        for (double y = -0.05; y < 1.05; y += 0.013) ASSERT_EQ(ranges(cells, x, y), ranges(fresh, x, y)) << where << " at (" << x << ", " << y << ")";
      // Each row's range holds exactly its particles.
      const int lowest = cells.row_of(0), highest = cells.row_of(static_cast<std::int32_t>(s.size()) - 1);
      for (int row = lowest; row <= highest; ++row) {
        const IndexRange r = cells.rows(row, row);
        for (std::int32_t i = r.begin; i < r.end; ++i) ASSERT_EQ(cells.row_of(i), row);
        if (r.begin > 0) ASSERT_LT(cells.row_of(r.begin - 1), row);
        if (r.end < static_cast<std::int32_t>(s.size())) ASSERT_GT(cells.row_of(r.end), row);
      }
    }
  }
}

// The ranges of two particles of a row together (forward_ranges(i, x_min, x_max, y_max), what the
// twin pair kernel walks), with j > i for i and j > i + 1 for i + 1: every pair within the radius
// of either, exactly once, against brute force; and nothing in them that the single particles'
// own ranges would not hold within the radius.
TEST(CellList, TwoParticlesRangesVisitEveryPairOnce) {
  for (const auto& [s, radius] : {std::pair{random_points(3000, 1.0, 41), 0.07}, std::pair{banded_points(3000, 0.31, 0.52, 43), 0.03}}) {
    ParticleStore store = s;
    CellList cells(CellGrid::covering(0, 0, 1, 1, radius));
    cells.rebuild(store);
    const Pairs expected = brute_force(store, radius);
    Pairs found;
    std::size_t visits = 0, twins = 0;
    auto within = [&](std::int32_t a, std::int32_t b) {
      const double dx = store.x[a] - store.x[b], dy = store.y[a] - store.y[b];
      return dx * dx + dy * dy < radius * radius;
    };
    const auto n = static_cast<std::int32_t>(store.size());
    for (std::int32_t i = 0; i < n;) {
      const bool twin = i + 1 < n && cells.row_of(i + 1) == cells.row_of(i);
      const std::int32_t i1 = twin ? i + 1 : i;
      const CellList::ForwardRanges r = cells.forward_ranges(i, std::min(store.x[i], store.x[i1]), std::max(store.x[i], store.x[i1]),
                                                             std::max(store.y[i], store.y[i1]));
      for (const IndexRange range : {r.row, r.above})
        for (std::int32_t j = range.begin; j < range.end; ++j)
          for (int half = 0; half < (twin ? 2 : 1); ++half) {
            const std::int32_t p = i + half;
            if (j <= p) continue;  // i + 1's pairs start after it
            if (within(p, j)) found.insert(std::minmax(store.id[p], store.id[j])), ++visits;
          }
      twins += twin;
      i += twin ? 2 : 1;
    }
    EXPECT_EQ(found, expected);
    EXPECT_EQ(visits, expected.size());  // no pair twice
    EXPECT_GT(twins, 500u);              // most particles went in twos
  }
}

TEST(LaneChunks, EveryIndexOfARangeIsOneLiveLaneAndDeadLanesStayInTheStore) {
  for (const std::int32_t n : {1, 5, kLanes, kLanes + 3, 50}) {
    for (std::int32_t begin = 0; begin <= n; ++begin)
      for (std::int32_t end = begin; end <= n; ++end) {
        std::vector<int> live(static_cast<std::size_t>(n), 0);
        bool in_store = true, lane_in_range = true;
        for_each_lane(IndexRange{begin, end}, n, [&](int l, std::int32_t j, bool is_live) {
          in_store = in_store && j >= 0 && j < n;
          lane_in_range = lane_in_range && l >= 0 && l < kLanes;
          if (is_live && j >= 0 && j < n) ++live[static_cast<std::size_t>(j)];
        });
        ASSERT_TRUE(in_store) << "n " << n << " [" << begin << ", " << end << ")";
        ASSERT_TRUE(lane_in_range);
        for (std::int32_t j = 0; j < n; ++j)
          ASSERT_EQ(live[static_cast<std::size_t>(j)], j >= begin && j < end ? 1 : 0) << "n " << n << " j " << j;
      }
  }
}

// The chunk skip test never drops a neighbour: for random points, ranges and radii, the live
// lanes within the radius are exactly the range's points within it (brute force), in either
// precision of the pair sums (the lanes' own r^2 in that precision).
template <class Real>
void expect_skipping_keeps_every_point_within_the_radius() {
  const ParticleStore s = random_points(300, 1.0, 23);
  const auto n = static_cast<std::int32_t>(s.size());
  const std::vector<Real> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end());
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::int32_t> index(0, n);
  int skipped_somewhere = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Real xi = Real(unit(rng)), yi = Real(unit(rng)), radius = Real(0.02 + 0.1 * unit(rng)), radius2 = radius * radius;
    std::int32_t begin = index(rng), end = index(rng);
    if (begin > end) std::swap(begin, end);
    std::vector<std::int32_t> found, expected;
    int visits = 0;
    auto within = [&](std::int32_t j) {
      const Real dx = xi - x[static_cast<std::size_t>(j)], dy = yi - y[static_cast<std::size_t>(j)];
      return dx * dx + dy * dy < radius2;
    };
    for_each_lane_within(IndexRange{begin, end}, n, x.data(), y.data(), xi, yi, radius2, [&](int, std::int32_t j, bool live) {
      ++visits;
      if (live && within(j)) found.push_back(j);
    });
    for (std::int32_t j = begin; j < end; ++j)
      if (within(j)) expected.push_back(j);
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "trial " << trial;
    skipped_somewhere += visits < kLanes * ((end - begin + kLanes - 1) / kLanes);
  }
  EXPECT_GT(skipped_somewhere, 100);  // the test did skip chunks
}

TEST(LaneChunks, SkippingFarChunksKeepsEveryPointWithinTheRadius) { expect_skipping_keeps_every_point_within_the_radius<double>(); }
TEST(LaneChunks, SkippingFarChunksKeepsEveryPointWithinTheRadiusInSinglePrecision) {
  expect_skipping_keeps_every_point_within_the_radius<float>();
}

TEST(LaneChunks, LaneSumsAddUpInLaneOrder) {
  LaneSums s;
  for (int l = 0; l < kLanes; ++l) s.ax[l] = l + 1, s.mu_max[l] = l == 3 ? 7.0 : 1.0;
  EXPECT_EQ(s.total_ax(), kLanes * (kLanes + 1) / 2);
  EXPECT_EQ(s.max_mu(), 7.0);
}


// 3D: points in a box (some beyond the grid, in its clamped border cells), every pair within the
// radius found once by the forward stencil and every probe's neighbours by the full one, against
// brute force; a sparse list too, which must still find every neighbour of any probe.
ParticleStore random_points_3d(int n, unsigned seed) {
  ParticleStore s(3);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(-0.05, 1.05), uy(-0.05, 0.55), uz(-0.05, 0.35);
  std::vector<NewParticle> ps;
  for (int i = 0; i < n; ++i) {
    NewParticle q{ux(gen), uy(gen), 1000, 1};
    q.z = uz(gen);
    ps.push_back(q);
  }
  s.assign(ps);
  return s;
}

double distance_3d(const ParticleStore& s, std::int32_t i, double px, double py, double pz) {
  return std::sqrt((s.x[i] - px) * (s.x[i] - px) + (s.y[i] - py) * (s.y[i] - py) + (s.z[i] - pz) * (s.z[i] - pz));
}

TEST(CellList, ThreeDimensionalStencilsAgainstBruteForce) {
  const double radius = 0.06;
  ParticleStore s = random_points_3d(4000, 21);
  CellList cells(CellGrid::covering(0, 0, 0, 1, 0.5, 0.3, radius));
  cells.rebuild(s);
  ASSERT_GT(cells.grid().nz, 3);
  for (std::int32_t i = 1; i < static_cast<std::int32_t>(s.size()); ++i) ASSERT_LE(cells.cell_of(i - 1), cells.cell_of(i));
  Pairs expected, found;
  std::size_t visits = 0;
  const auto n = static_cast<std::int32_t>(s.size());
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j)
      if (distance_3d(s, i, s.x[j], s.y[j], s.z[j]) < radius) expected.insert(std::minmax(s.id[i], s.id[j]));
  for (std::int32_t i = 0; i < n; ++i)
    cells.for_each_forward_range(i, s.x[i], s.y[i], s.z[i], [&](IndexRange r) {
      for (std::int32_t j = r.begin; j < r.end; ++j)
        if (distance_3d(s, i, s.x[j], s.y[j], s.z[j]) < radius) found.insert(std::minmax(s.id[i], s.id[j])), ++visits;
    });
  EXPECT_EQ(found, expected);
  EXPECT_EQ(visits, expected.size());  // no pair twice
  EXPECT_GT(expected.size(), 1000u);

  CellList sparse(CellGrid::covering(0, 0, 0, 1, 0.5, 0.3, radius), CellList::Density::Sparse);
  ParticleStore few = random_points_3d(60, 22);
  sparse.rebuild(few);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> ux(-0.1, 1.1), uy(-0.1, 0.6), uz(-0.1, 0.4);
  for (int probe = 0; probe < 1500; ++probe) {
    const double px = ux(gen), py = uy(gen), pz = uz(gen);
    for (auto [list, store] : {std::pair{&cells, &s}, std::pair{&sparse, &few}}) {
      std::set<int> want, got;
      for (std::int32_t j = 0; j < static_cast<std::int32_t>(store->size()); ++j)
        if (distance_3d(*store, j, px, py, pz) < radius) want.insert(store->id[j]);
      list->for_each_neighbour_range(px, py, pz, [&](IndexRange r) {
        for (std::int32_t j = r.begin; j < r.end; ++j)
          if (distance_3d(*store, j, px, py, pz) < radius) got.insert(store->id[j]);
      });
      EXPECT_EQ(got, want) << "probe (" << px << ", " << py << ", " << pz << ")";
    }
  }
  // After the points move a little, the merge of the movers keeps the order and the pairs.
  for (std::int32_t i = 0; i < n; ++i) s.z[i] += 0.004 * std::sin(37.0 * i), s.x[i] += 0.003 * std::cos(11.0 * i);
  cells.rebuild(s);
  for (std::int32_t i = 1; i < n; ++i) ASSERT_LE(cells.cell_of(i - 1), cells.cell_of(i));
  for (std::int32_t i = 0; i < n; ++i) ASSERT_EQ(cells.cell_of(i), cells.grid().cell(s.x[i], s.y[i], s.z[i])) << i;
}

// The 3D ranges of two particles of a row together (what the twin pair kernel walks in 3D), with
// j > i for i and j > i + 1 for i + 1 in the first range, the rest of their row: every pair within
// the radius of either, exactly once, against brute force.
TEST(CellList, ThreeDimensionalTwoParticlesRangesVisitEveryPairOnce) {
  const double radius = 0.06;
  ParticleStore s = random_points_3d(6000, 45);
  CellList cells(CellGrid::covering(0, 0, 0, 1, 0.5, 0.3, radius));
  cells.rebuild(s);
  const auto n = static_cast<std::int32_t>(s.size());
  Pairs expected, found;
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j)
      if (distance_3d(s, i, s.x[j], s.y[j], s.z[j]) < radius) expected.insert(std::minmax(s.id[i], s.id[j]));
  std::size_t visits = 0, twins = 0;
  for (std::int32_t i = 0; i < n;) {
    const bool twin = i + 1 < n && cells.row_of(i + 1) == cells.row_of(i);
    const std::int32_t i1 = twin ? i + 1 : i;
    const CellList::TwinForwardRanges3 r =
        cells.forward_ranges(i, std::min(s.x[i], s.x[i1]), std::max(s.x[i], s.x[i1]), s.y[i], s.z[i], s.y[i1], s.z[i1]);
    ASSERT_GE(r.count, 1);
    ASSERT_LE(r.count, 5);
    for (int k = 0; k < r.count; ++k)
      for (std::int32_t j = r.range[k].begin; j < r.range[k].end; ++j)
        for (int half = 0; half < (twin ? 2 : 1); ++half) {
          const std::int32_t p = i + half;
          if (k == 0 && j <= p) continue;  // in their own row, i + 1's pairs start after it
          ASSERT_GT(j, p) << "a range after the row holds a particle stored before it";
          if (distance_3d(s, p, s.x[j], s.y[j], s.z[j]) < radius) found.insert(std::minmax(s.id[p], s.id[j])), ++visits;
        }
    twins += twin;
    i += twin ? 2 : 1;
  }
  EXPECT_EQ(found, expected);
  EXPECT_EQ(visits, expected.size());  // no pair twice
  EXPECT_GT(expected.size(), 3000u);
  EXPECT_GT(twins, 1000u);  // many particles went in twos
}

}  // namespace
}  // namespace dambreak
