#pragma once
// Kernel choice: the names are the strings the case JSON accepts ("schemes.kernel").
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/kernels/cubic_spline.hpp"
#include "engine/kernels/wendland_c2.hpp"

namespace dambreak {

enum class KernelKind { WendlandC2, CubicSpline };

inline constexpr std::string_view kernel_name(KernelKind k) {
  return k == KernelKind::WendlandC2 ? "wendland-c2" : "cubic-spline";
}

// Calls f(kernel) with the concrete kernel type, so hot loops are compiled once per kernel.
template <class F>
decltype(auto) with_kernel(KernelKind kind, double h, F&& f) {
  switch (kind) {
    case KernelKind::WendlandC2: return f(WendlandC2{h});
    case KernelKind::CubicSpline: return f(CubicSpline{h});
  }
  throw std::logic_error("unknown kernel kind");
}

// The same for kernels normalised in `dimension` (2 or 3) dimensions.
template <class F>
decltype(auto) with_kernel(KernelKind kind, int dimension, double h, F&& f) {
  if (dimension != 3) return with_kernel(kind, h, f);
  switch (kind) {
    case KernelKind::WendlandC2: return f(WendlandC2Kernel<3>{h});
    case KernelKind::CubicSpline: return f(CubicSplineKernel<3>{h});
  }
  throw std::logic_error("unknown kernel kind");
}

}  // namespace dambreak
