#include "server/service/result_bodies.hpp"

namespace dambreak::service {

std::shared_ptr<const std::string> ResultBodies::get(const std::shared_ptr<const nlohmann::json>& snapshot, const std::string& key,
                                                     const std::function<std::string()>& make) {
  {
    std::lock_guard lock(mutex_);
    for (const Entry& e : entries_)
      if (e.key == key && e.snapshot.lock() == snapshot) return e.body;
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
