#pragma once
// How far apart a team's first two threads run: the time a cache line takes to go from one core
// to the other and back (two hand-offs of one atomic). On a virtual machine the host puts two
// vCPUs on the two hyperthreads of one core, on cores that share a cache or on cores apart, and
// the guest can neither see nor choose which, and which one it is decides what two threads gain
// (measured: docs/performance.md).
// `dambreak bench` prints it beside each timing so a timing says which it had.
#include <chrono>
#include <optional>

#include "engine/parallel/thread_team.hpp"

namespace dambreak {

struct RoundTripProbe {
  int rounds = 4000;                            // round trips a batch
  int batches = 5;                              // the median batch counts
  std::chrono::microseconds batch_budget{10000};  // a batch stops here (a thread off its core), its time / its round trips kept
};

// Nanoseconds a round trip between members 0 and 1 of `team`: the median batch (one in which the
// host takes a thread off its core for a moment does not count); none for a team of one. Throws
// std::invalid_argument when rounds, batches or the budget is below 1.
std::optional<double> core_round_trip_ns(ThreadTeam& team, const RoundTripProbe& probe = {});

}  // namespace dambreak
