#include "engine/parallel/block_partials.hpp"

#include <algorithm>
#include <cassert>

#include "engine/parallel/threads.hpp"

namespace dambreak {

void BlockPartials::plan(const std::vector<Window>& windows, int fields) {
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

void BlockPartials::zero(std::size_t block) {
  double* first = data_.data() + offset_[block] * fields_;
  std::fill(first, first + size(block) * fields_, 0.0);
}

void BlockPartials::reduce(std::int32_t n, std::span<double* const> out, std::span<const double> start) const {
  assert(out.size() == static_cast<std::size_t>(fields_) && start.size() == out.size());
  const auto blocks = static_cast<std::int64_t>(windows_.size());
  // Each thread takes a stretch of j and walks the run of blocks that hold it: both ends of the
  // run only move forward as j grows (lo and hi are monotone), and every block in it holds j.
  const int threads = team_size(), t = thread_index();
  const std::int32_t j0 = static_cast<std::int32_t>(static_cast<std::int64_t>(n) * t / threads);
  const std::int32_t j1 = static_cast<std::int32_t>(static_cast<std::int64_t>(n) * (t + 1) / threads);
  std::int64_t first = 0, last = 0;  // blocks [first, last) hold j
  for (std::int32_t j = j0; j < j1; ++j) {
    while (first < blocks && windows_[static_cast<std::size_t>(first)].hi <= j) ++first;
    if (last < first) last = first;
    while (last < blocks && windows_[static_cast<std::size_t>(last)].lo <= j) ++last;
    for (int f = 0; f < fields_; ++f) {
      double sum = start[static_cast<std::size_t>(f)];
      for (std::int64_t b = first; b < last; ++b) {
        const auto u = static_cast<std::size_t>(b);
        assert(windows_[u].lo <= j && j < windows_[u].hi);
        sum += data_[static_cast<std::size_t>(offset_[u] * fields_ + f * size(u) + (j - windows_[u].lo))];
      }
      out[static_cast<std::size_t>(f)][j] = sum;
    }
  }
}

}  // namespace dambreak
