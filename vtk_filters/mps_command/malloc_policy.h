// How `mps run` asks glibc's malloc to keep the memory of the step's short-lived arrays.
//
// Each step allocates and frees arrays of a few to 24 bytes a particle (the neighbour search's
// binning, the conjugate gradient's vectors, the preconditioner's diagonal and coarse factor). By
// default glibc maps arrays above a threshold that it raises as such arrays are freed (up to
// 32 MB) and gives the top of its heap back once 2x that is free: every step then faulted the
// same arrays' pages in anew (21,000 to 49,000 page faults in the 143 steps of the dam break at l0
// 0.006; 15,000 with the policy below, 3,000 of them the program's start: `OMP_NUM_THREADS=1 perf
// stat -e page-faults build/bin/mps run cases/dam_break_2d/case.json --preset paper-divergence --set
// l0=0.006 --set time.dt=0.0007 --set time.end=0.1 --set time.output_interval=0.1 --out OUT --quiet`,
// and `perf stat -e page-faults build/bin/mps list`).
//
// keep_step_arrays_on_the_heap(n) fixes the threshold at 32 bytes a particle and never trims the
// heap: the step's short-lived arrays stay on the heap and reuse the pages of the step before,
// while the arrays of 100 bytes a particle and more (neighbour pairs, their weights, the pressure
// matrix), which grow as the flow changes, are mapped and unmapped whole, leaving no holes, so
// the peak memory stays where it was. Where the C library is not glibc it does nothing.
#pragma once
#include <cstddef>

void keep_step_arrays_on_the_heap(std::size_t particles);
