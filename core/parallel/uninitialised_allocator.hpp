// std::vector storage whose resize leaves new elements of trivial types uninitialised: std::vector's
// resize zero-fills them on the calling thread, and for arrays that a parallel loop then writes in
// full that fill (and the page faults of a fresh block) ran on one thread while the others waited.
// With this, each thread's first write touches its own part.
#pragma once
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace mps {

template <typename T>
class UninitialisedAllocator : public std::allocator<T> {
 public:
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  // Value-initialisation (what resize asks for) becomes default-initialisation: none for int,
  // long, double or an Eigen fixed-size vector.
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <typename T>
using UninitialisedVector = std::vector<T, UninitialisedAllocator<T>>;

}  // namespace mps
