// A model whose per-particle fields live from one step to the next (k-epsilon's k and
// eps): a checkpoint must save them, or a resumed run would restart them from their
// initial values and leave the uninterrupted run's path. Models with only scratch
// arrays (recomputed every step) do not implement this.
#pragma once
#include <vector>

namespace mps {

class CarriesFields {
 public:
  virtual ~CarriesFields() = default;
  virtual std::vector<std::vector<double>> carried_fields() const = 0;
  // Called with what carried_fields() returned, in the same run of the same case.
  virtual void restore_carried_fields(std::vector<std::vector<double>> fields) = 0;
};

}  // namespace mps
