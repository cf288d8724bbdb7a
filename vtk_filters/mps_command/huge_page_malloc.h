// Transparent huge pages for malloc's memory, for `mps run`.
#pragma once

// When the kernel gives transparent huge pages on request (the Debian default, "madvise") and
// GLIBC_TUNABLES does not say glibc.malloc.hugetlb, restarts the program (the same argv) with
// glibc.malloc.hugetlb=1 added: glibc reads its tunables only when a program starts. Returns when
// nothing is to be done or the restart failed (the run then goes on as it is). Set
// GLIBC_TUNABLES=glibc.malloc.hugetlb=0 to run without it (e.g. under valgrind, whose children
// would run outside it).
//
// Why: every step allocates and frees arrays of a few MB (the search's binning, the solver's vectors,
// Eigen's coarse factorisation); glibc returns them to the kernel, and each step took 4 KB page
// faults on them anew (80,000 in 30 steps at l0 0.003), one thread at a time. With 2 MB pages those
// fall to 7,000: the l0 0.003 dam break ran 9 % faster on one thread and 25 % on two, for 0.2-1.5 MB
// more peak memory (README, "Huge pages").
void restart_with_huge_page_malloc(char** argv);
