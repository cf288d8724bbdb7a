// How the particle loops that visit each particle's neighbours are shared among OpenMP threads:
// as OMP_SCHEDULE chooses (`schedule(runtime)`) where it is set, and else statically, in contiguous
// shares that each loop moves toward equal time on the threads (particle_shares.hpp); the default
// is set by use_default_loop_schedule, called when a Simulation is built (libgomp's own default
// would be dynamic with chunks of one particle).
//
// Static keeps each particle on the same thread from loop to loop, so that the fields a thread
// writes in one loop are in its own core's cache when it reads them in the next: on this 2-core
// machine 3.5 % more particle-steps a second than dynamic chunks of 256 on two threads (commit
// 247e3c2's message). On a host whose cores run at unequal speeds
// the shares follow, as they balance time; where the speeds change faster than from one run of a
// loop to the next, OMP_SCHEDULE=dynamic,256 lets the threads take chunks as they finish (commit
// 5344f16's message).
// Each particle's result is computed the same way whichever thread takes it, so these loops'
// results do not depend on the schedule.
#pragma once

namespace mps {

// Sets the calling thread's run-time schedule to static unless OMP_SCHEDULE is set (not empty).
void use_default_loop_schedule();

// Whether the calling thread's run-time schedule is static.
bool loops_share_statically();

}  // namespace mps
