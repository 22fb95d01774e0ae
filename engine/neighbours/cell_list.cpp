#include "engine/neighbours/cell_list.hpp"

namespace dambreak {

void CellList::rebuild(ParticleStore& store) {
  const auto n = static_cast<std::int32_t>(store.size());
  const auto cells = static_cast<std::size_t>(grid_.cell_count());
  start_.assign(cells + 1, 0);  // no allocation after the first call: sizes do not change
  key_.resize(static_cast<std::size_t>(n));
  bool sorted = true;
  for (std::int32_t i = 0; i < n; ++i) {
    key_[i] = grid_.cell(store.x[i], store.y[i]);
    ++start_[key_[i] + 1];
    if (i > 0 && key_[i] < key_[i - 1]) sorted = false;
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  if (sorted) return;  // already in cell order: nothing to move
  order_.resize(static_cast<std::size_t>(n));
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::int32_t i = 0; i < n; ++i) order_[fill_[key_[i]]++] = i;  // stable counting sort
  store.permute(order_);
  for (std::size_t c = 0; c < cells; ++c)  // keys in the new order
    for (std::int32_t k = start_[c]; k < start_[c + 1]; ++k) key_[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(c);
}

}  // namespace dambreak
