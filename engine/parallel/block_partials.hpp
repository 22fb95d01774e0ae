#pragma once
// Partial sums of a pair-once loop kept per block of particles i rather than per thread, so that
// any thread may run any block (block_claims.hpp: a core slowed for a moment, by another job or
// an HTTP request, no longer holds the other at the barrier) and the sums still come out
// bit-identical on every run and on any number of threads. Block b's pairs reach the particles j
// of a window [lo_b, hi_b) of the store; each block zeroes and fills its own buffer over its
// window, and reduce() adds, for each j, the buffers of the blocks whose windows hold it, in
// block order.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/parallel/threads.hpp"

namespace dambreak {

struct Window {
  std::int32_t lo = 0, hi = 0;  // [lo, hi): the indices a block's pairs may write
};

template <class T>
class BasicBlockPartials {
 public:
  // Windows with lo and hi each non-decreasing over the blocks; fields: arrays per window.
  void plan(const std::vector<Window>& windows, int fields);
  // The block's array for one field, shifted so that it is indexed by the store's own j.
  T* field(std::size_t block, int f) { return data_.data() + offset_[block] * fields_ + f * size(block) - windows_[block].lo; }
  void zero(std::size_t block);
  // out[f][j] = start[f] + the sum over the blocks whose windows hold j, in block order, of their
  // field f at j, for every field f and j in [0, n); shared by the members of a parallel region
  // (each sums its own_stretch(n), threads.hpp) or run by a thread alone.
  void reduce(const TeamMember& member, std::int32_t n, std::span<double* const> out, std::span<const double> start) const;

 private:
  std::int64_t size(std::size_t block) const { return windows_[block].hi - windows_[block].lo; }
  std::vector<Window> windows_;
  std::vector<std::int64_t> offset_;  // elements before the block's window, per field
  std::vector<T> data_;
  int fields_ = 0;
};

using BlockPartials = BasicBlockPartials<double>;
using FloatBlockPartials = BasicBlockPartials<float>;

}  // namespace dambreak
