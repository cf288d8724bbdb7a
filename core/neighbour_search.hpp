// Cell-linked neighbour search, O(N): particles are binned in cells of side re,
// each particle looks at the 3^d cells around its own. The result is a CSR list
// (offsets, indices, distances) of all pairs closer than re, built in parallel.
#pragma once
#include <vector>

#include "particles.hpp"

namespace mps {

class NeighbourSearch {
 public:
  // Domain box of the cell grid; particles outside it must be marked lost first.
  void configure(const Vec3& domain_min, const Vec3& domain_max, double radius, int dimension);
  void build(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);

  // Distances anew after small moves (a collision step) without a new search.
  void refresh_distances(const std::vector<Vec3>& position);
  double radius() const { return radius_; }
  std::size_t begin(std::size_t i) const { return offset_[i]; }
  std::size_t end(std::size_t i) const { return offset_[i + 1]; }
  int neighbour(std::size_t k) const { return index_[k]; }
  double distance(std::size_t k) const { return distance_[k]; }
  std::size_t pair_count() const { return index_.size(); }
  bool contains(const Vec3& x) const;

 private:
  long cell_of(const Vec3& x) const;
  template <typename Visit>
  void for_each_candidate(const std::vector<Vec3>& position, std::size_t i, Visit visit) const;

  int dimension_ = 2;
  double radius_ = 0.0;
  Vec3 origin_ = Vec3::Zero();
  long cells_[3] = {1, 1, 1};
  std::vector<long> cell_start_;
  std::vector<int> cell_particles_;
  std::vector<long> particle_cell_;
  std::vector<std::size_t> offset_;
  std::vector<int> index_;
  std::vector<double> distance_;
};

}  // namespace mps
