// Neighbour pairs for the operators, from a Verlet list (issue 27). The pairs within the list
// radius plus a skin are found by a cell-linked search, O(N) (particles binned in cells of side
// radius, each particle looking at the cells that its circle or sphere of radius + skin meets), and
// kept while no particle has moved half the skin since: every pair now closer than the radius is
// then in it. Each build() checks that (exactly, one pass over the particles) and searches anew only
// when it fails, taking the pairs closer than the radius in the same pass; otherwise it takes them
// out of the Verlet list at the new positions. Either way the result, a CSR list (begin, end,
// indices) of all pairs closer than the radius, is the list, in the order, that a search at these
// positions gives (by the neighbour's index, within each class of radii below: each Verlet row is
// sorted by index when searched), so every sum over it runs in the same order whenever the Verlet
// list was built: results are those of a search at every build() bit for bit, and a run resumed
// from a checkpoint, which searches anew (invalidate), repeats the uninterrupted run bit for bit.
// Index order also makes a row's columns of the pressure equation (numbered in particle order) one
// sorted run per class, which the assembly merges in one pass (sort_row_entries.hpp).
// Both lists are filled in parallel in one pass: the particles are cut into contiguous blocks,
// several per thread, each filling its own region of the list, sized from the last fill with some
// room (a region that overflows has the fill repeated with larger ones); a thread takes the next
// block when it finishes one.
// The operators' radii (use_radii) order each particle's pairs: those closer than the smallest
// radius first, then those closer than the next, each class in the order above, so that an operator
// at one of these radii loops over begin(i) .. end(i, re) without a distance test (issue 27: one pair
// structure for every phase; a test per pair was a mispredicted branch for half of them). The kernel
// weight w(r, re) of each pair closer than re is stored for each of these radii by build()
// (weights): every operator of a step reads the same w, so the kernel is evaluated once per
// pair and radius.
// It stores no distances (8 bytes a pair less, issue 7): an operator that needs r_ij
// computes it (pair_distance, the search's own number).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/kernel.hpp"
#include "model/particles.hpp"
#include "parallel/particle_shares.hpp"
#include "parallel/uninitialised_allocator.hpp"

namespace mps {

class PairWeights;

// Rows of pairs in compressed form (particle i's: begin(i) .. end(i) - 1), a view of a list that the
// NeighbourSearch owns: valid until its next build().
class PairRows {
 public:
  PairRows(const std::size_t* begin, const std::size_t* end, const int* index) : begin_(begin), end_(end), index_(index) {}
  std::size_t begin(std::size_t i) const { return begin_[i]; }
  std::size_t end(std::size_t i) const { return end_[i]; }
  int neighbour(std::size_t k) const { return index_[k]; }

 private:
  const std::size_t* begin_;
  const std::size_t* end_;
  const int* index_;
};

class NeighbourSearch {
 public:
  // Domain box of the cell grid; particles outside it must be marked lost first. `skin`: how much
  // farther than `radius` the Verlet list reaches; 0 searches anew at every build().
  void configure(const Vec3& domain_min, const Vec3& domain_max, double radius, int dimension,
                 double skin = 0.0);
  // The radii the operators read (none above radius()) and their kernel: from the next build() on,
  // each particle's pairs are kept by these radii (end(i, re)) and their weights stored (weights).
  void use_radii(const Kernel& kernel, const std::vector<double>& radii);
  // The pairs closer than radius() at `position`, of the particles that are not lost, in the rows of
  // the fluid and wall particles (a dummy's and a lost particle's rows are empty): from the Verlet
  // list while it holds them all, else from a new search (the same list either way).
  void build(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  // The next build() searches anew (a restored checkpoint: other positions, other lost particles).
  void invalidate() { verlet_valid_ = false; }
  // Searches (Verlet lists built) and build() calls since configure().
  long searches() const { return searches_; }
  long builds() const { return builds_; }
  // Pairs listed now (closer than radius()) and in the Verlet list (closer than radius + skin at its
  // search), summed over the particles: what the benchmark's bytes-moved model reads.
  std::size_t pair_count() const;
  std::size_t verlet_pair_count() const;

  // Searches anew unless the Verlet list holds every pair closer than radius() at `position`: then
  // candidates() are a superset of those pairs (the collision step at r*, which reads them before the
  // pairs at r* are taken out of it by the build() after its moves).
  void update_verlet_list(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  // The Verlet list: the pairs closer than radius + skin at the last search, in no order of distance.
  PairRows candidates() const { return PairRows(verlet_.begin.data(), verlet_.end.data(), verlet_index_.data()); }
  // Particle i's pairs closer than re at `position`, out of the Verlet list (which must hold there:
  // update_verlet_list), by the tests of a build() on the same numbers (r^2 < radius^2, then r <
  // radius, or r < re below it), in the order of the neighbour's index: their indices into `index`
  // and distances into `distance`, each with room for verlet_row_size(i); returns how many. A phase
  // that reads the pairs once takes them so, with no rows built (issue 27: the viscous term at r^n of
  // a step whose pressure is at r*). The same pairs in that order whenever the list holds, so a run
  // resumed from a checkpoint, which searches anew, sums them as the uninterrupted one did.
  std::size_t pairs_within(const std::vector<Vec3>& position, const std::vector<ParticleType>& type, std::size_t i,
                           double re, int* index, double* distance) const;
  std::size_t verlet_row_size(std::size_t i) const { return verlet_.end[i] - verlet_.begin[i]; }
  // The pairs closer than radius() at the last build(), as rows (begin, end and neighbour below).
  PairRows rows() const { return PairRows(pairs_.begin.data(), pairs_.end.data(), index_.data()); }
  double radius() const { return radius_; }
  double skin() const { return skin_; }
  std::size_t begin(std::size_t i) const { return pairs_.begin[i]; }
  std::size_t end(std::size_t i) const { return pairs_.end[i]; }
  // The end of particle i's pairs closer than re: re one of use_radii()'s, or radius() or more.
  std::size_t end(std::size_t i, double re) const;
  int neighbour(std::size_t k) const { return index_[k]; }
  // kernel.weight(r_ij, re) of the pairs closer than re (k < end(i, re)), looked up once per
  // operator (PairWeights below).
  PairWeights weights(const Kernel& kernel, double re) const;
  bool contains(const Vec3& x) const;

 private:
  // One list of pairs in blocks of particles, each block's pairs in its own region.
  struct Regions {
    std::vector<std::size_t> begin, end;  // particle i's pairs: begin[i] .. end[i] - 1
    std::vector<std::size_t> region;      // block t writes pairs region[t] .. region[t + 1] - 1
    std::vector<std::size_t> used;        // pairs each region needed in the last fill
    ParticleShares shares;                // the threads' runs of blocks (fill)
    void prepare(std::size_t n);
    void size(const std::vector<std::size_t>& needed);
  };
  struct RowScratch {  // one thread's: a particle's pairs before they go to their region
    std::vector<int> index;
    std::vector<double> distance;
    std::vector<int> class_index;  // the same pairs by radius class (order_by_radii)
    std::vector<double> class_distance;
    std::vector<std::uint8_t> pair_class;
    std::vector<std::pair<int, double>> candidates;  // a search's: neighbour and r^2
  };
  [[noreturn]] static std::size_t no_class_for(double re);
  long cell_of(const Vec3& x) const;
  std::size_t filter_row(const std::vector<Vec3>& position, const std::vector<ParticleType>& type, long i,
                         const int* v, std::size_t m, int* out, RowScratch& scratch);
  bool verlet_holds(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) const;
  void search(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  bool search_and_fill(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  std::size_t finish_row(long i, int* index, double* distance, std::size_t near, RowScratch& scratch);
  std::size_t no_pairs(long i, std::size_t k);
  void order_by_radii(long i, int* index, double* distance, std::size_t count, RowScratch& scratch);
  void store_weights(long i, std::size_t first, const double* distance, std::size_t count);
  std::size_t inner_class(double re) const;
  template <typename Visit>
  void for_each_candidate(std::size_t i, const Vec3& xi, Visit visit) const;
  void bin_particles(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  template <typename Row>
  bool fill(Regions& list, long n, Row row);
  void size_pairs();
  void release_binning();

  int dimension_ = 2;
  double radius_ = 0.0;
  double skin_ = 0.0;
  Vec3 origin_ = Vec3::Zero();
  long cells_[3] = {1, 1, 1};
  double verlet_radius_ = 0.0;  // radius + skin
  std::vector<long> cell_start_;
  // The binning, rebuilt by every search, written in full on the threads (no zero fill first).
  UninitialisedVector<long> block_slot_;  // per thread's block of particles and cell, its next slot
  UninitialisedVector<int> cell_particles_;
  UninitialisedVector<Vec3> cell_position_;  // positions in cell order: the candidate scan reads memory in sequence
  UninitialisedVector<long> particle_cell_;
  // The Verlet list: pairs closer than radius + skin at search_position_ (NaN for the particles then
  // lost), each particle's by index.
  Regions verlet_;
  UninitialisedVector<int> verlet_index_;
  std::vector<Vec3> search_position_;
  bool verlet_valid_ = false;
  long searches_ = 0, builds_ = 0;
  // The pairs closer than radius() and their weights, left unwritten when they grow (size_pairs):
  // the fill writes every pair on the threads, each touching the new pages of its own regions first.
  Regions pairs_;
  UninitialisedVector<int> index_;
  const Kernel* kernel_ = nullptr;
  // use_radii()'s below radius(), ascending, and per particle where the pairs closer than each end
  // (inner_end_[s][i] pairs from begin(i)).
  std::vector<double> inner_radius_;
  std::vector<UninitialisedVector<std::uint32_t>> inner_end_;
  // Per radius of use_radii(), per pair closer than it: the weights at the last build().
  std::vector<double> weight_radius_;
  std::vector<UninitialisedVector<double>> weight_;
};

// |x_j - x_i|: for a listed pair at the positions of the last build(), sqrt of the
// squared norm the search compared, so bit for bit the distance the search tested.
inline double pair_distance(const std::vector<Vec3>& position, std::size_t i, int j) {
  return (position[j] - position[i]).norm();
}

// kernel.weight(r_ij, re) of pair k of particle i at `position` (those of the last build()): the
// stored value when re is a cached radius of this kernel, computed otherwise (the same number
// either way). The lookup of the stored array is done once, not once per pair.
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

// Which of the inner radii re is.
inline std::size_t NeighbourSearch::inner_class(double re) const {
  for (std::size_t s = 0; s < inner_radius_.size(); ++s) {
    if (inner_radius_[s] == re) return s;
  }
  return no_class_for(re);
}

inline std::size_t NeighbourSearch::end(std::size_t i, double re) const {
  if (re >= radius_) return pairs_.end[i];
  return pairs_.begin[i] + inner_end_[inner_class(re)][i];
}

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
