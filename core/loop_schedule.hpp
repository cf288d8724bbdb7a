// How the particle loops that visit each particle's neighbours are shared among OpenMP threads:
// in chunks of kNeighbourLoopChunk particles, each taken by the next thread that is free
// (schedule(dynamic, kNeighbourLoopChunk)). The work per particle varies along the index (walls and
// dummies skip most loops, the fluid's surface has fewer neighbours), and on a shared machine one
// core can run slower than another: with equal static shares the faster thread waited at the end
// of each loop. Each particle's result is computed the same way whichever thread takes it, so
// these loops' results do not depend on the schedule.
#pragma once

namespace mps {

constexpr int kNeighbourLoopChunk = 256;

}  // namespace mps
