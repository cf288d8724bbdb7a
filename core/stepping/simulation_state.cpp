// Simulation::state and restore: the checkpoint's view of a run (simulation.hpp, SimulationState).
#include <utility>

#include "model/carried_fields.hpp"
#include "model/errors.hpp"
#include "stepping/catalogue.hpp"
#include "stepping/simulation.hpp"

namespace mps {

SimulationState Simulation::state() const {
  SimulationState s;
  s.particles = particles_;
  s.statistics = stats_;
  s.phase_seconds = timer_.seconds();
  for_each_model(models_, [&](const char* category, const auto* model) {
    if (const auto* carrier = dynamic_cast<const CarriesFields*>(model)) {
      s.model_fields[category] = carrier->carried_fields();
    }
  });
  return s;
}

void Simulation::restore(const SimulationState& s) {
  const auto mismatch = [&](const std::string& what) {
    throw InputError(spec_.name + ": the checkpoint does not belong to this case (" + what + ")");
  };
  if (s.particles.dimension != particles_.dimension) mismatch("another dimension");
  if (s.particles.size() != particles_.size()) {
    mismatch(std::to_string(s.particles.size()) + " particles, the case builds " +
             std::to_string(particles_.size()));
  }
  std::size_t carriers = 0;
  for_each_model(models_, [&](const char* category, auto* model) {
    auto* carrier = dynamic_cast<CarriesFields*>(model);
    if (!carrier) return;
    ++carriers;
    const auto found = s.model_fields.find(category);
    if (found == s.model_fields.end()) mismatch(std::string("no fields of its ") + category + " model");
    carrier->restore_carried_fields(found->second);
  });
  if (carriers != s.model_fields.size()) mismatch("fields of a model this case does not use");
  particles_ = s.particles;
  if (particles_.id.size() != particles_.size()) particles_.number_in_scene_order();  // a state put together by hand
  probes_.follow(particles_);  // the state's order may be another than the one before
  stats_ = s.statistics;
  timer_.restore(s.phase_seconds);
  // The Verlet list is of the positions before: the next step searches anew. Its pairs are those
  // of the uninterrupted run (neighbour_search.hpp: they do not depend on when the list was built).
  neighbours_.invalidate();
}

}  // namespace mps
