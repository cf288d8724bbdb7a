// Simulation::reorders_now and reorder_by_cell: the particles sorted by cell now and then, for
// locality (cell_order.hpp). Every step's sums then run in another order, so a run that reorders
// gives the results of one that does not to round-off, not bit for bit; it repeats itself bit for
// bit (the order depends only on the state and the step count, and checkpoints save it).
#include <utility>

#include "model/carried_fields.hpp"
#include "stepping/simulation.hpp"

namespace mps {

// Before steps K, 2K, ... (counted from the run's start, so that a resumed run reorders where the
// uninterrupted one did; the constructor puts the scene in cell order); K = solver.reorder_interval,
// 0: never.
bool Simulation::reorders_now() const {
  const long interval = spec_.solver.reorder_interval;
  return interval > 0 && stats_.steps > 0 && stats_.steps % interval == 0;
}

// Everything indexed by particle that lives from one step to the next moves with the particles:
// their arrays (id included), the fields the models carry (k-epsilon's k and eps; the pressure's
// warm start is particles_.pressure) and the probes' particles. The rest is scratch written anew by
// every step (simulation.hpp; the models' own arrays, the pressure rows). The Verlet list is of the
// old order: the next build() searches anew.
void Simulation::reorder_by_cell() {
  const std::vector<std::int32_t> order = cell_order(particles_, reorder_grid_);
  permute(particles_, order);
  for_each_model(models_, [&](const char*, auto* model) {
    auto* carrier = dynamic_cast<CarriesFields*>(model);
    if (!carrier) return;
    std::vector<std::vector<double>> fields = carrier->carried_fields();
    for (auto& field : fields) permute(field, order);
    carrier->restore_carried_fields(std::move(fields));
  });
  probes_.follow(particles_);
  neighbours_.invalidate();
}

}  // namespace mps
