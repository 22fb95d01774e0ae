#pragma once
// The bodies of GET /jobs/{id}/results/{part} for the result snapshots that clients are polling.
// A running job's results are replaced by a new snapshot every progress interval, and until then
// every poll of a part is answered with the same bytes: serialising them once a snapshot keeps
// clients that poll back to back from taking the CPU the simulation needs (each answer had copied
// the part's JSON tree and dumped it: 12 kB of energy series a poll on the paper case at dx 0.01).
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dambreak::service {

class ResultBodies {
 public:
  // The body for `key` (the part and anything else the body depends on) of `snapshot`, made by
  // make() unless a body of the same snapshot and key is kept. A snapshot no longer held anywhere
  // else is never matched (its entries hold it weakly: a new snapshot at the same address is new).
  std::shared_ptr<const std::string> get(const std::shared_ptr<const nlohmann::json>& snapshot, const std::string& key,
                                         const std::function<std::string()>& make);

 private:
  static constexpr std::size_t kKept = 32;  // bodies: a few parts of a few jobs being polled
  struct Entry {
    std::weak_ptr<const nlohmann::json> snapshot;
    std::string key;
    std::shared_ptr<const std::string> body;
  };
  std::mutex mutex_;
  std::vector<Entry> entries_;
  std::size_t next_ = 0;  // the entry to replace next once all are used
};

}  // namespace dambreak::service
