#pragma once
// A reordering of an array in which most elements keep their place, as runs of consecutive
// indices shifted alike: when particles change cell, each shifts every particle stored between
// its old and new places by one, so from one evaluation to the next a quarter of the paper case's
// fluid may move, but in a few dozen runs.
#include <algorithm>
#include <cstdint>
#include <span>

namespace dambreak {

struct MovedRun {  // new indices [to, to + length) take old ones [from, from + length)
  std::int32_t to, from, length;
};

// a[run.to + m] = a[run.from + m] for every run, in place: every run's source copied into the
// buffer (as long as all runs together) first, since one run's destination may be another's
// source. A run of one (a particle that changed cell) is copied without a call.
template <class T>
void move_runs(T* a, T* buffer, std::span<const MovedRun> runs) {
  T* at = buffer;
  for (const MovedRun& r : runs) at = r.length == 1 ? (*at = a[r.from], at + 1) : std::copy_n(a + r.from, r.length, at);
  at = buffer;
  for (const MovedRun& r : runs) {
    if (r.length == 1) a[r.to] = *at++;
    else std::copy_n(at, r.length, a + r.to), at += r.length;
  }
}

}  // namespace dambreak
