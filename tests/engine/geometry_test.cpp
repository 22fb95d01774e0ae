// Plane geometry of beds and outlines (engine/geometry): each against a hand-worked figure.
#include <gtest/gtest.h>

#include "engine/geometry/bed_profile.hpp"
#include "engine/geometry/polygon.hpp"

namespace dambreak {
namespace {

const Path kUnitSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // counter-clockwise

TEST(Geometry, AreaAndOrientation) {
  EXPECT_DOUBLE_EQ(signed_area(kUnitSquare), 1.0);
  const Path cw(kUnitSquare.rbegin(), kUnitSquare.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), -1.0);
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {4, 0}, {0, 3}}), 6.0);
}

TEST(Geometry, ContainsByTheEvenOddRule) {
  EXPECT_TRUE(contains(kUnitSquare, {0.5, 0.5}));
  EXPECT_FALSE(contains(kUnitSquare, {1.5, 0.5}));
  EXPECT_FALSE(contains(kUnitSquare, {0.5, -0.1}));
  const Path notch{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};  // a U
  EXPECT_FALSE(contains(notch, {1.5, 2}));
  EXPECT_TRUE(contains(notch, {0.5, 2}));
  EXPECT_TRUE(contains(notch, {1.5, 0.5}));
}

TEST(Geometry, FindsCrossingEdges) {
  EXPECT_FALSE(first_crossing(kUnitSquare, true));
  const Path bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const auto c = first_crossing(bowtie, true);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->first, 0u);
  EXPECT_EQ(c->second, 2u);
  // A vertex touching a far edge, and an edge folding back along its neighbour.
  EXPECT_TRUE(first_crossing({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}, true));
  EXPECT_TRUE(first_crossing({{0, 0}, {2, 0}, {1, 0}}, false));
  // Open paths: the last edge does not join the first.
  EXPECT_FALSE(first_crossing({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, false));
}

TEST(Geometry, NearestPoints) {
  const Point q = nearest_on_segment({0, 0}, {2, 0}, {1, 5});
  EXPECT_DOUBLE_EQ(q.x, 1);
  EXPECT_DOUBLE_EQ(q.y, 0);
  const Point end = nearest_on_segment({0, 0}, {2, 0}, {3, 1});
  EXPECT_DOUBLE_EQ(end.x, 2);
  const Point corner = nearest_on_path(kUnitSquare, true, {1.5, 1.5});
  EXPECT_DOUBLE_EQ(corner.x, 1);
  EXPECT_DOUBLE_EQ(corner.y, 1);
}

TEST(Geometry, OffsetsByMitres) {
  const Path cw(kUnitSquare.rbegin(), kUnitSquare.rend());  // interior on the right of travel
  const Path in = offset_to_right(cw, true, 0.25);
  EXPECT_NEAR(signed_area(in), -0.25, 1e-12);  // a square of side 0.5
  for (const Point& p : in) {
    EXPECT_NEAR(std::abs(p.x - 0.5), 0.25, 1e-12);
    EXPECT_NEAR(std::abs(p.y - 0.5), 0.25, 1e-12);
  }
  // An open L (down, then along): the inner corner's mitre at distance d sqrt(2) from it.
  const Path l = offset_to_right({{0, 1}, {0, 0}, {1, 0}}, false, 0.1);
  EXPECT_NEAR(l[0].x, -0.1, 1e-12);
  EXPECT_NEAR(l[0].y, 1.0, 1e-12);
  EXPECT_NEAR(l[1].x, -0.1, 1e-12);
  EXPECT_NEAR(l[1].y, -0.1, 1e-12);
  EXPECT_NEAR(l[2].x, 1.0, 1e-12);
  EXPECT_NEAR(l[2].y, -0.1, 1e-12);
}

TEST(Geometry, SamplesEdgesInWholeSteps) {
  const Path s = sample_path({{0, 0}, {1, 0}, {1, 0.5}}, false, 0.25);
  ASSERT_EQ(s.size(), 7u);  // 4 steps, 2 steps, and the last vertex
  EXPECT_DOUBLE_EQ(s[1].x, 0.25);
  EXPECT_DOUBLE_EQ(s[6].y, 0.5);
  EXPECT_EQ(sample_path(kUnitSquare, true, 0.1).size(), 40u);
  // A step rounds to the nearest whole number: 1.04 in steps of 0.1 is 10 steps of 0.104.
  EXPECT_EQ(sample_path({{0, 0}, {1.04, 0}}, false, 0.1).size(), 11u);
}

TEST(Geometry, BedHeightIsLinearBetweenPoints) {
  const BedProfile bed({{0, 0}, {25.5, 0}, {28.5, 0.4}, {31.5, 0}, {38, 0}});
  EXPECT_DOUBLE_EQ(bed.height(10), 0);
  EXPECT_DOUBLE_EQ(bed.height(28.5), 0.4);
  EXPECT_NEAR(bed.height(27), 0.2, 1e-15);
  EXPECT_NEAR(bed.height(30.375), 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(bed.height(-1), 0);
  EXPECT_DOUBLE_EQ(bed.highest(), 0.4);
  EXPECT_TRUE(BedProfile().flat());
  EXPECT_DOUBLE_EQ(BedProfile().height(3), 0);
}

}  // namespace
}  // namespace dambreak
