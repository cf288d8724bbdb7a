// Neighbour pairs for the operators, from a Verlet list (issue 27). The pairs within the list
// radius plus a skin are found by a cell-linked search, O(N) (particles binned in cells of side
// radius, each particle looking at the cells that its circle or sphere of radius + skin meets), and
// kept while no particle has moved half the skin since: every pair now closer than the radius is
// then in it. Each build() checks that (exactly, one pass over the particles) and searches anew only
// when it fails, taking the pairs closer than the radius in the same pass; otherwise it takes them
// out of the Verlet list at the new positions. Either way the result, a CSR list (begin, end,
// indices) of all pairs closer than the radius, is the list, in the order, that a cell search at the
// radius at these positions gives (by the neighbour's cell, then its index: the search before the
// Verlet list, for_each_candidate), so every sum over it runs in the same order whenever the Verlet
// list was built: results are those of a search at every build() bit for bit, and a run resumed
// from a checkpoint, which searches anew (invalidate), repeats the uninterrupted run bit for bit.
// Both lists are filled in parallel in one pass: the particles are cut into contiguous blocks,
// several per thread, each filling its own region of the list, sized from the last fill with some
// room (a region that overflows has the fill repeated with larger ones); a thread takes the next
// block when it finishes one.
// Optionally it keeps the kernel weight w(r, re) of every pair for the radii the
// operators use (cache_weights): every operator of a step reads the same w, so the
// kernel is evaluated once per pair and radius instead of once per operator; they are computed
// anew at every build() (and refresh()) from the distances at its positions.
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
  // Domain box of the cell grid; particles outside it must be marked lost first. `skin`: how much
  // farther than `radius` the Verlet list reaches; 0 searches anew at every build().
  void configure(const Vec3& domain_min, const Vec3& domain_max, double radius, int dimension,
                 double skin = 0.0);
  // From the next build() on, build() and refresh() store w(r, re) of each pair for each of
  // these radii (call it before build(): until then weight() has no stored values to read).
  void cache_weights(const Kernel& kernel, const std::vector<double>& radii);
  // The pairs closer than radius() at `position`, of the particles that are not lost: from the
  // Verlet list while it holds them all, else from a new search (the same list either way).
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

  // After small moves (a collision step), without a new search: drops the pairs that are now at
  // or beyond the radius (every listed pair stays closer than radius()) and stores the weights anew.
  void refresh(const std::vector<Vec3>& position);
  double radius() const { return radius_; }
  double skin() const { return skin_; }
  std::size_t begin(std::size_t i) const { return pairs_.begin[i]; }
  std::size_t end(std::size_t i) const { return pairs_.end[i]; }
  int neighbour(std::size_t k) const { return index_[k]; }
  // Whether pair k of particle i is closer than re at `position` (those of the last build() or
  // refresh()): every listed pair is closer than radius(), so only a smaller re needs the distance.
  bool within(const std::vector<Vec3>& position, std::size_t i, std::size_t k, double re) const;
  // kernel.weight(r_ij, re) of the listed pairs, looked up once per operator (PairWeights below).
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
  };
  long cell_of(const Vec3& x) const;
  std::size_t filter_row(const std::vector<Vec3>& position, long i, const int* v, std::size_t m, int* out,
                         RowScratch& scratch) const;
  bool verlet_holds(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) const;
  void search(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  bool search_and_fill(const std::vector<Vec3>& position);
  std::size_t finish_row(int* index, double* distance, std::size_t near) const;
  template <typename Visit>
  void for_each_candidate(std::size_t i, const Vec3& xi, Visit visit) const;
  void bin_particles(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  template <typename Row>
  bool fill(Regions& list, long n, Row row);
  void size_pairs();
  void order_keys(const std::vector<Vec3>& position, const std::vector<ParticleType>& type);
  void release_binning();
  void store_weights(std::size_t first, const double* distance, std::size_t count);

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
  // lost), each particle's kept in the order of order_key_ at the last build().
  Regions verlet_;
  UninitialisedVector<int> verlet_index_;
  std::vector<Vec3> search_position_;
  bool verlet_valid_ = false;
  long searches_ = 0, builds_ = 0;
  // Per particle, at the last build(): its cell in the grid of side radius times n plus its index
  // (the order of a cell search at that radius), -1 for a lost one.
  UninitialisedVector<long> order_key_;
  // The pairs closer than radius() and their weights, left unwritten when they grow (size_pairs):
  // the fill writes every pair on the threads, each touching the new pages of its own regions first.
  Regions pairs_;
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
