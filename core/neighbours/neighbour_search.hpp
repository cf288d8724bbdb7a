// Cell-linked neighbour search, O(N): particles are binned in cells of side re,
// each particle looks at the 3^d cells around its own. The result is a CSR list
// (begin, end, indices) of all pairs closer than re, built in parallel in one pass:
// the particles are cut into contiguous blocks, several per thread, each filling its own region
// of the list, sized from the last build with some room (a region that overflows has the build
// repeated with larger ones); a thread takes the next block when it finishes one.
// Optionally it keeps the kernel weight w(r, re) of every pair for the radii the
// operators use (cache_weights): every operator of a step reads the same w, so the
// kernel is evaluated once per pair and radius instead of once per operator.
// It stores no distances (8 bytes a pair less, issue 7): an operator that needs r_ij
// computes it (pair_distance, the search's own number), and one that only asks whether a
// pair is closer than its re (within) needs none when re is the search radius.
#pragma once
#include <vector>

#include "kernels/kernel.hpp"
#include "model/particles.hpp"
#include "parallel/particle_shares.hpp"
#include "parallel/uninitialised_allocator.hpp"

namespace mps {

class PairWeights;

class NeighbourSearch {
 public:
  // Domain box of the cell grid; particles outside it must be marked lost first.
  void configure(const Vec3& domain_min, const Vec3& domain_max, double radius, int dimension);
  // From the next build() on, build() and refresh() store w(r, re) of each pair for each of
  // these radii (call it before build(): until then weight() has no stored values to read).
  void cache_weights(const Kernel& kernel, const std::vector<double>& radii);
  void build(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);

  // After small moves (a collision step), without a new search: drops the pairs that are now at
  // or beyond the radius (every listed pair stays closer than radius()) and stores the weights anew.
  void refresh(const std::vector<Vec3>& position);
  double radius() const { return radius_; }
  std::size_t begin(std::size_t i) const { return begin_[i]; }
  std::size_t end(std::size_t i) const { return end_[i]; }
  int neighbour(std::size_t k) const { return index_[k]; }
  // Whether pair k of particle i is closer than re at `position` (those of the last build() or
  // refresh()): every listed pair is closer than radius(), so only a smaller re needs the distance.
  bool within(const std::vector<Vec3>& position, std::size_t i, std::size_t k, double re) const;
  // kernel.weight(r_ij, re) of the listed pairs, looked up once per operator (PairWeights below).
  PairWeights weights(const Kernel& kernel, double re) const;
  bool contains(const Vec3& x) const;

 private:
  long cell_of(const Vec3& x) const;
  template <typename Visit>
  void for_each_candidate(std::size_t i, const Vec3& xi, Visit visit) const;
  void bin_particles(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  bool fill_regions(const std::vector<Vec3>& position);
  void size_regions(const std::vector<std::size_t>& used);
  void release_binning();
  void store_weights(std::size_t first, const std::vector<double>& distance);

  int dimension_ = 2;
  double radius_ = 0.0;
  Vec3 origin_ = Vec3::Zero();
  long cells_[3] = {1, 1, 1};
  std::vector<long> cell_start_;
  // The binning, rebuilt by every build(), written in full on the threads (no zero fill first).
  UninitialisedVector<long> block_slot_;  // per thread's block of particles and cell, its next slot
  UninitialisedVector<int> cell_particles_;
  UninitialisedVector<Vec3> cell_position_;  // positions in cell order: the candidate scan reads memory in sequence
  UninitialisedVector<long> particle_cell_;
  std::vector<std::size_t> begin_, end_;
  std::vector<std::size_t> region_;  // block t writes pairs region_[t] .. region_[t + 1] - 1
  std::vector<std::size_t> used_;    // pairs each region needed in the last fill
  ParticleShares block_shares_;      // the threads' runs of blocks (fill_regions)
  // The pairs and their weights, left unwritten when they grow (size_regions): the fill writes
  // every pair on the threads, each touching the new pages of its own regions first.
  UninitialisedVector<int> index_;
  const Kernel* kernel_ = nullptr;
  std::vector<double> weight_radius_;
  std::vector<UninitialisedVector<double>> weight_;  // per cached radius, per pair
};

// |x_j - x_i|: for a listed pair at the positions of the last build() or refresh(), sqrt of the
// squared norm the search compared, so bit for bit the distance the search tested.
inline double pair_distance(const std::vector<Vec3>& position, std::size_t i, int j) {
  return (position[j] - position[i]).norm();
}

inline bool NeighbourSearch::within(const std::vector<Vec3>& position, std::size_t i, std::size_t k,
                                    double re) const {
  return re >= radius_ || pair_distance(position, i, index_[k]) < re;
}

// kernel.weight(r_ij, re) of pair k of particle i at `position` (those of the last build() or
// refresh()): the stored value when re is a cached radius of this kernel, computed otherwise (the
// same number either way). The lookup of the stored array is done once, not once per pair.
class PairWeights {
 public:
  PairWeights(const double* stored, const int* index, const Kernel& kernel, double re)
      : stored_(stored), index_(index), kernel_(kernel), re_(re) {}
  double operator()(const std::vector<Vec3>& position, std::size_t i, std::size_t k) const {
    return stored_ ? stored_[k] : kernel_.weight(pair_distance(position, i, index_[k]), re_);
  }

 private:
  const double* stored_;
  const int* index_;
  const Kernel& kernel_;
  double re_;
};

inline PairWeights NeighbourSearch::weights(const Kernel& kernel, double re) const {
  const double* stored = nullptr;
  if (&kernel == kernel_) {
    for (std::size_t s = 0; s < weight_radius_.size(); ++s) {
      if (weight_radius_[s] == re) stored = weight_[s].data();
    }
  }
  return PairWeights(stored, index_.data(), kernel, re);
}

}  // namespace mps
