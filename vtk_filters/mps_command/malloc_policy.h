// How `mps run` asks glibc's malloc to keep the memory of the step's short-lived arrays.
//
// Each step allocates and frees arrays of a few to 24 bytes a particle (the neighbour search's
// binning, the conjugate gradient's vectors, the preconditioner's diagonal and coarse factor). By
// default glibc maps arrays above a threshold that it raises as such arrays are freed (up to
// 32 MB) and gives the top of its heap back once 2x that is free: every step then faulted the
// same arrays' pages in anew: 59,000 page faults in 143 steps of the dam break at l0 0.006, at
// about 9 us a fault on this virtual machine some 10 % of the run (more on two threads, whose
// faults contend in one address space); 25,000 with the policy below.
//
// keep_step_arrays_on_the_heap(n) fixes the threshold at 32 bytes a particle and never trims the
// heap: the step's short-lived arrays stay on the heap and reuse the pages of the step before,
// while the arrays of 100 bytes a particle and more (neighbour pairs, their weights, the pressure
// matrix), which grow as the flow changes, are mapped and unmapped whole, leaving no holes.
// Measured on the paper-divergence dam break: the same peak memory (within 5 B a particle), 6-13 %
// more particle-steps per second (README, "Speed, time step and blow-ups").
#pragma once
#include <cstddef>

// Returns false where the C library has no such settings (not glibc): malloc stays as it was.
bool keep_step_arrays_on_the_heap(std::size_t particles);
