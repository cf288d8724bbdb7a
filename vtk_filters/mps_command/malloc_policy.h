// How `mps run` asks glibc's malloc to keep the memory of the step's short-lived arrays.
//
// Each step allocates and frees arrays of a few to 24 bytes a particle (the neighbour search's
// binning, the conjugate gradient's vectors, the preconditioner's diagonal and coarse factor). By
// default glibc maps arrays above a threshold that it raises as such arrays are freed (up to
// 32 MB) and gives the top of its heap back once 2x that is free: every step then faulted the
// same arrays' pages in anew: 49,000 page faults in the 143 steps of the dam break at l0 0.006
// (about 9 us each on this virtual machine; the two threads of a run fault in one address space).
// With the policy below 15,000, of which 3,000 are the program's start.
//
// keep_step_arrays_on_the_heap(n) fixes the threshold at 32 bytes a particle and never trims the
// heap: the step's short-lived arrays stay on the heap and reuse the pages of the step before,
// while the arrays of 100 bytes a particle and more (neighbour pairs, their weights, the pressure
// matrix), which grow as the flow changes, are mapped and unmapped whole, leaving no holes.
// Measured on the paper-divergence dam break: the same peak memory (within 10 B a particle), 5-10 %
// more particle-steps per second on one thread, 7-10 % on two (README, "Speed, time step and
// blow-ups").
#pragma once
#include <cstddef>

// Returns false where the C library has no such settings (not glibc): malloc stays as it was.
bool keep_step_arrays_on_the_heap(std::size_t particles);
