#include "parallel/loop_schedule.hpp"

#include <omp.h>

#include <cstdlib>

namespace mps {

void use_default_loop_schedule() {
  const char* chosen = std::getenv("OMP_SCHEDULE");
  if (chosen == nullptr || *chosen == '\0') omp_set_schedule(omp_sched_static, 0);
}

bool loops_share_statically() {
  omp_sched_t kind;
  int chunk;
  omp_get_schedule(&kind, &chunk);
  return (static_cast<unsigned>(kind) & ~static_cast<unsigned>(omp_sched_monotonic)) == omp_sched_static;
}

}  // namespace mps
