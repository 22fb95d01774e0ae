#pragma once
// What the pair sums read of the particles j, in the precision of their arithmetic. Double reads
// the store itself. Single reads float copies made once per rate evaluation (PairMirror), so that
// the lanes hold 8 floats in one AVX2 register, where 8 doubles take two, and convert nothing: the
// pair terms in single precision, positions and integration in double, as DualSPHysics computes
// them (Dominguez et al. 2022, Comp. Part. Mech. 9:867). A pair's relative position is rounded to about 1e-7 m
// in a tank a few metres long, 1e-5 of the kernel support at dx = 0.01 m.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/particles/particle_store.hpp"

namespace dambreak {

template <class Real>
struct PairSource {
  const Real *x, *y, *vx, *vy, *rho, *p_rho2, *volume, *c, *mass;
  std::int32_t n;  // particles
  const Real *z = nullptr, *vz = nullptr;  // 3D only
};

inline PairSource<double> pair_source(const ParticleStore& s) {
  return {s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), s.rho.data(), s.p_rho2.data(), s.volume.data(), s.c.data(),
          s.mass.data(), static_cast<std::int32_t>(s.size()), s.three_d() ? s.z.data() : nullptr, s.three_d() ? s.vz.data() : nullptr};
}

// Float copies of the fields a PairSource reads (z and vz of a 3D store too).
class PairMirror {
 public:
  void resize(const ParticleStore& s) {
    three_d_ = s.three_d();
    for (std::vector<float>* f : fields()) f->resize(s.size());
  }
  // Copies particles [begin, end) of s (sized by resize(s) first), rounded to nearest.
  void copy(const ParticleStore& s, std::int64_t begin, std::int64_t end) {
    const Field* from[] = {&s.x, &s.y, &s.vx, &s.vy, &s.rho, &s.p_rho2, &s.volume, &s.c, &s.mass, &s.z, &s.vz};
    const std::span<std::vector<float>* const> to = fields();
    for (std::size_t f = 0; f < to.size(); ++f) {
      const double* __restrict a = from[f]->data();
      float* __restrict b = to[f]->data();
      for (std::int64_t i = begin; i < end; ++i) b[i] = static_cast<float>(a[i]);
    }
  }
  PairSource<float> source() const {
    return {x_.data(),    y_.data(), vx_.data(),   vy_.data(),
            rho_.data(),  p_rho2_.data(), volume_.data(), c_.data(),
            mass_.data(), static_cast<std::int32_t>(x_.size()), three_d_ ? z_.data() : nullptr, three_d_ ? vz_.data() : nullptr};
  }

 private:
  // The copies in the order of copy()'s sources; z and vz only for a 3D store.
  std::span<std::vector<float>* const> fields() {
    all_ = {&x_, &y_, &vx_, &vy_, &rho_, &p_rho2_, &volume_, &c_, &mass_, &z_, &vz_};
    return std::span(all_).first(three_d_ ? all_.size() : all_.size() - 2);
  }
  std::vector<float> x_, y_, vx_, vy_, rho_, p_rho2_, volume_, c_, mass_, z_, vz_;
  std::array<std::vector<float>*, 11> all_{};
  bool three_d_ = false;
};

}  // namespace dambreak
