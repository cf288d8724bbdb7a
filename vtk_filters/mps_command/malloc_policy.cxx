#include "malloc_policy.h"

#include <algorithm>
#include <climits>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace {
// glibc keeps requests below its mmap threshold on the heap; 32 B a particle lies between the
// step's arrays (at most 24 B a particle) and the pair and matrix arrays (100 B and more).
constexpr std::size_t kThresholdBytesPerParticle = 32;
// glibc's own floor (128 KiB) and ceiling (32 MiB on 64-bit) for the threshold.
constexpr std::size_t kMinimumThreshold = std::size_t{128} << 10;
constexpr std::size_t kMaximumThreshold = std::size_t{32} << 20;
}  // namespace

void keep_step_arrays_on_the_heap(std::size_t particles) {
#ifdef __GLIBC__
  const std::size_t threshold =
      std::clamp(kThresholdBytesPerParticle * particles, kMinimumThreshold, kMaximumThreshold);
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(threshold));
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#else
  (void)particles;
#endif
}
