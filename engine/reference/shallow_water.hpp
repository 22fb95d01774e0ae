#pragma once
// Closed-form shallow-water dam breaks on a flat frictionless bed, dam at x_dam, reservoir depth
// h0 upstream, c0 = sqrt(g h0), xi = (x - x_dam) / t.
//  Ritter (1892), dry bed:  h = (2 c0 - xi)^2 / (9 g) for -c0 < xi < 2 c0.
//  Stoker (1957), tailwater h1 > 0: a rarefaction fan, a uniform middle state hm, a bore of
//  speed S; hm solves 2 (c0 - sqrt(g hm)) = (hm - h1) sqrt(g (hm + h1) / (2 hm h1)).
namespace dambreak {

class DamBreakSolution {
 public:
  DamBreakSolution(double h0, double h1, double x_dam, double gravity);
  double depth(double x, double t) const;
  // Leading edge (dry bed) or bore (wet bed) position at time t.
  double front(double t) const;
  double middle_depth() const { return hm_; }
  double bore_speed() const { return s_; }

 private:
  double h0_, h1_, x_dam_, g_, c0_, hm_ = 0, um_ = 0, cm_ = 0, s_ = 0;
};

// Mangeney, Heinrich & Roche (2000), Pure Appl. Geophys. 157:1081, frictionless: a layer of
// uniform depth h0 (normal to the bed) released at rest on a plane inclined at theta, the dam at
// s_dam, s along the plane downhill. Ritter's solution with g cos(theta) for g, carried down the
// plane at the acceleration m = g sin(theta): xi = (s - s_dam - m t^2 / 2) / t, c0 = sqrt(g cos(theta) h0),
// h = (2 c0 - xi)^2 / (9 g cos(theta)) for -c0 < xi < 2 c0. Holds until a wave from the layer's
// upstream end reaches the part compared.
class InclinedDamBreak {
 public:
  InclinedDamBreak(double h0_normal, double theta, double s_dam, double gravity);
  double depth_normal(double s, double t) const;
  double front(double t) const;  // s of the leading edge

 private:
  double h0_, s_dam_, g_cos_, m_, c0_;
};

}  // namespace dambreak
