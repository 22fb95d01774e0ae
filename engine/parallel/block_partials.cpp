#include "engine/parallel/block_partials.hpp"

#include <algorithm>
#include <cassert>

#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

namespace dambreak {

template <class T>
void BasicBlockPartials<T>::plan(const std::vector<Window>& windows, int fields) {
  windows_ = windows;
  fields_ = fields;
  offset_.resize(windows.size());
  std::int64_t total = 0;
  for (std::size_t b = 0; b < windows.size(); ++b) {
    assert(b == 0 || (windows[b].lo >= windows[b - 1].lo && windows[b].hi >= windows[b - 1].hi));
    offset_[b] = total;
    total += size(b);
  }
  if (data_.size() < static_cast<std::size_t>(total * fields)) data_.resize(static_cast<std::size_t>(total * fields));
}

template <class T>
void BasicBlockPartials<T>::zero(std::size_t block) {
  T* first = data_.data() + offset_[block] * fields_;
  std::fill(first, first + size(block) * fields_, 0.0);
}

template <class T>
DAMBREAK_VECTOR_CLONES void BasicBlockPartials<T>::reduce(const TeamMember& member, std::int32_t n, std::span<double* const> out, std::span<const double> start) const {
  assert(out.size() == static_cast<std::size_t>(fields_) && start.size() == out.size());
  // Each thread takes a stretch of j and adds the blocks' buffers into it one block after another,
  // in block order: every j gets start + its blocks' values in the same order on any thread count,
  // and each block's part is one contiguous, vectorised loop.
  const Stretch own = own_stretch(n, member);
  const auto j0 = static_cast<std::int32_t>(own.begin), j1 = static_cast<std::int32_t>(own.end);
  for (int f = 0; f < fields_; ++f) {
    double* __restrict sum = out[static_cast<std::size_t>(f)];
    std::fill(sum + j0, sum + j1, start[static_cast<std::size_t>(f)]);
    for (std::size_t b = 0; b < windows_.size(); ++b) {
      const std::int32_t lo = std::max(j0, windows_[b].lo), hi = std::min(j1, windows_[b].hi);
      const T* __restrict part = data_.data() + offset_[b] * fields_ + f * size(b) - windows_[b].lo;
      for (std::int32_t j = lo; j < hi; ++j) sum[j] += part[j];
    }
  }
}

template class BasicBlockPartials<double>;
template class BasicBlockPartials<float>;

}  // namespace dambreak
