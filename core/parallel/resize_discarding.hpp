// Growing a buffer whose contents are rewritten anyway. std::vector::resize beyond the capacity
// copies the old elements into the new block before freeing the old one, so both are held at once:
// for the pair list and the pressure matrix that moment was the run's peak memory (issue 7).
#pragma once
#include <vector>

namespace mps {

// v gets n elements of unspecified value, the caller writes them all. When n exceeds the capacity
// the old block is freed first and the new one has room for n + spare elements (no doubling as in
// push_back; a spare of a few per cent keeps a size that drifts up from reallocating every step).
template <typename T, typename Allocator>
void resize_discarding(std::vector<T, Allocator>& v, std::size_t n, std::size_t spare = 0) {
  if (n > v.capacity()) {
    std::vector<T, Allocator>().swap(v);
    v.reserve(n + spare);
  }
  v.resize(n);
}

}  // namespace mps
