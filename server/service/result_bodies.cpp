#include "server/service/result_bodies.hpp"

namespace dambreak::service {

std::shared_ptr<const std::string> ResultBodies::get(const std::shared_ptr<const nlohmann::json>& snapshot, const std::string& key,
                                                     const std::function<std::string()>& make) {
  // The same snapshot: the same control block (owner order both ways), which the entry's weak
  // pointer keeps from being reused. No lock(): that could make the cache a snapshot's last owner
  // and free its whole tree under the mutex.
  auto same = [&](const Entry& e) { return !e.snapshot.owner_before(snapshot) && !snapshot.owner_before(e.snapshot); };
  {
    std::lock_guard lock(mutex_);
    for (Entry& e : entries_) {
      if (e.key == key && same(e)) return e.body;
      if (e.body && e.snapshot.expired()) e.body.reset();  // a finished snapshot's body: freed
    }
  }
  auto body = std::make_shared<const std::string>(make());  // outside the lock: other polls go on
  std::lock_guard lock(mutex_);
  Entry entry{snapshot, key, body};
  for (Entry& e : entries_)
    if (e.snapshot.expired()) return e = std::move(entry), body;  // a finished snapshot's place
  if (entries_.size() < kKept) {
    entries_.push_back(std::move(entry));
  } else {
    entries_[next_] = std::move(entry);
    next_ = (next_ + 1) % kKept;
  }
  return body;
}

}  // namespace dambreak::service
