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

}  // namespace dambreak
