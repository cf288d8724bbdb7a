#include "neighbours/neighbour_search.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "parallel/loop_schedule.hpp"
#include "parallel/resize_discarding.hpp"

namespace mps {

namespace {
// Enough blocks that a thread that finishes early takes more, and that the runs of blocks of the
// threads can be balanced to a few per cent, few enough that the room each region keeps (64 pairs)
// stays small.
constexpr std::size_t kBlocksPerThread = 32;

// Whether a particle has pairs of its own. A dummy particle only fills its neighbours' sums (their
// number density, the wall's normal): no operator sums over a dummy's own pairs (each reads the rows
// of fluid or wall particles), so it has none, which saves the search, the weights and the memory of
// a third of a scene with two dummy layers. A lost particle has none either.
bool has_pairs(ParticleType t) { return t == ParticleType::fluid || t == ParticleType::wall; }

// Inside a parallel region: fill_block(b) for every block of [0, blocks), in each thread's run of
// blocks (shares) where the loops share statically, else taken one by one as threads finish.
template <typename FillBlock>
void fill_each_block(const ParticleShares& shares, long blocks, bool in_runs, FillBlock fill_block) {
  if (in_runs) {
    shares.run_own_range(blocks, [&](long first, long last) {
      for (long b = first; b < last; ++b) fill_block(b);
    });
  } else {
#pragma omp for schedule(dynamic, 1)
    for (long t = 0; t < blocks; ++t) fill_block(t);
  }
}
}  // namespace

void NeighbourSearch::configure(const Vec3& domain_min, const Vec3& domain_max, double radius,
                                int dimension, double skin) {
  dimension_ = dimension;
  radius_ = radius;
  skin_ = std::max(0.0, skin);
  origin_ = domain_min;
  verlet_radius_ = radius_ + skin_;
  for (int a = 0; a < 3; ++a) {
    const double extent = domain_max[a] - domain_min[a];
    cells_[a] = (a < dimension) ? std::max(1L, static_cast<long>(std::ceil(extent / radius))) : 1L;
  }
  cell_start_.assign(static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2] + 1), 0);
  verlet_valid_ = false;
  searches_ = builds_ = 0;
}

void NeighbourSearch::use_radii(const Kernel& kernel, const std::vector<double>& radii) {
  kernel_ = &kernel;
  weight_radius_.clear();
  for (double re : radii) {
    if (std::find(weight_radius_.begin(), weight_radius_.end(), re) == weight_radius_.end()) {
      weight_radius_.push_back(re);
    }
  }
  weight_.assign(weight_radius_.size(), {});
  inner_radius_.clear();
  for (double re : weight_radius_) {
    if (re < radius_) inner_radius_.push_back(re);
  }
  std::sort(inner_radius_.begin(), inner_radius_.end());
  if (inner_radius_.size() > 2) throw std::logic_error("NeighbourSearch::use_radii: at most three radii");
  inner_end_.assign(inner_radius_.size(), {});
  verlet_valid_ = false;
}

std::size_t NeighbourSearch::no_class_for(double re) {
  throw std::logic_error("NeighbourSearch::end(i, re): re = " + std::to_string(re) +
                         " m is below the search radius and not one of use_radii()'s");
}

bool NeighbourSearch::contains(const Vec3& x) const {
  for (int a = 0; a < dimension_; ++a) {
    const double c = (x[a] - origin_[a]) / radius_;
    if (!(c >= 0.0) || c >= static_cast<double>(cells_[a])) return false;
  }
  return true;
}

long NeighbourSearch::cell_of(const Vec3& x) const {
  long c[3] = {0, 0, 0};
  for (int a = 0; a < dimension_; ++a) c[a] = static_cast<long>((x[a] - origin_[a]) / radius_);
  return (c[2] * cells_[1] + c[1]) * cells_[0] + c[0];
}

// visit(j, r^2, near) for the candidates in cell order, which within a cell is index order; near:
// r^2 below (radius + skin)^2 and j not i, a coin toss to the branch predictor, left to visit to use
// without a branch. The cells of side radius are scanned as far as radius + skin reaches: in each row of cells (along x), the run of
// cells that the circle (sphere) of radius + skin around x_i meets, found with a margin far above
// rounding (the exact test is the candidate's r^2).
template <typename Visit>
void NeighbourSearch::for_each_candidate(std::size_t i, const Vec3& xi, Visit visit) const {
  const long home = particle_cell_[i];
  const long cx = home % cells_[0];
  const long cy = (home / cells_[0]) % cells_[1];
  const long cz = home / (cells_[0] * cells_[1]);
  const long reach = std::max(1L, static_cast<long>(std::ceil(verlet_radius_ / radius_ - 1e-12)));
  const long dz_reach = dimension_ == 3 ? reach : 0;
  const double r2max = verlet_radius_ * verlet_radius_;
  const double margin = 1e-9 * radius_;
  // How far x_i lies from the near side of row or layer c + d of cells along axis a (0 within it).
  const auto gap = [&](int a, long c, long d) {
    if (d == 0) return 0.0;
    const double side = origin_[a] + static_cast<double>(d > 0 ? c + d : c + d + 1) * radius_;
    return std::max(0.0, std::abs(side - xi[a]) - margin);
  };
  for (long dz = -dz_reach; dz <= dz_reach; ++dz) {
    const long z = cz + dz;
    if (z < 0 || z >= cells_[2]) continue;
    const double gz = gap(2, cz, dz);
    for (long dy = -reach; dy <= reach; ++dy) {
      const long y = cy + dy;
      if (y < 0 || y >= cells_[1]) continue;
      const double gy = gap(1, cy, dy);
      const double rest = r2max - gy * gy - gz * gz;
      if (rest <= 0.0) continue;
      const double half = std::sqrt(rest) + margin;
      const long x_first = std::max({0L, cx - reach, static_cast<long>(std::floor((xi[0] - half - origin_[0]) / radius_))});
      const long x_last =
          std::min({cells_[0] - 1, cx + reach, static_cast<long>(std::floor((xi[0] + half - origin_[0]) / radius_))});
      if (x_first > x_last) continue;
      // The cells of a row follow each other in the cell order: one run of candidates.
      const long row = (z * cells_[1] + y) * cells_[0];
      const long run_first = cell_start_[row + x_first], run_last = cell_start_[row + x_last + 1];
      if (dimension_ == 2) {
        for (long k = run_first; k < run_last; ++k) {
          const double dx = cell_position_[k][0] - xi[0], dy = cell_position_[k][1] - xi[1];
          const double r2 = dx * dx + dy * dy;  // as squaredNorm() sums it: + 0^2 changes no bit
          visit(cell_particles_[k], r2, (r2 < r2max) & (static_cast<std::size_t>(cell_particles_[k]) != i));
        }
      } else {
        for (long k = run_first; k < run_last; ++k) {
          const double r2 = (cell_position_[k] - xi).squaredNorm();
          visit(cell_particles_[k], r2, (r2 < r2max) & (static_cast<std::size_t>(cell_particles_[k]) != i));
        }
      }
    }
  }
}

// Counting sort of particles by cell, on the threads: thread t counts and places the contiguous block
// t of particles, its slots in each cell after those of the blocks before it, so the particles of a
// cell stay in index order (the order of a one-thread sort: the pair list is the same on any count).
// The slots are numbered on the threads too, each over a contiguous range of cells after the
// particles of the ranges before it: on one thread that pass read every block's counts, half of them
// from the other core's cache.
void NeighbourSearch::bin_particles(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  const long n = static_cast<long>(position.size());
  const long cells = static_cast<long>(cell_start_.size()) - 1;
  const long threads = omp_get_max_threads();
  particle_cell_.resize(static_cast<std::size_t>(n));
  block_slot_.resize(static_cast<std::size_t>(threads * cells));
  std::vector<long> range_particles(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(static_cast<int>(threads))
  {
    const long t = omp_get_thread_num();
    const long first = n * t / threads, last = n * (t + 1) / threads;
    long* slot = block_slot_.data() + t * cells;
    std::fill(slot, slot + cells, 0L);
    for (long i = first; i < last; ++i) {
      particle_cell_[i] = type[i] == ParticleType::lost ? -1 : cell_of(position[i]);
      if (particle_cell_[i] >= 0) ++slot[particle_cell_[i]];
    }
#pragma omp barrier
    const long cell_first = cells * t / threads, cell_last = cells * (t + 1) / threads;
    long in_range = 0;
    for (long c = cell_first; c < cell_last; ++c) {
      for (long b = 0; b < threads; ++b) in_range += block_slot_[b * cells + c];
    }
    range_particles[t] = in_range;
#pragma omp barrier
    long next = 0;
    for (long u = 0; u < t; ++u) next += range_particles[u];
    for (long c = cell_first; c < cell_last; ++c) {
      cell_start_[c] = next;
      for (long b = 0; b < threads; ++b) {
        const long count = block_slot_[b * cells + c];
        block_slot_[b * cells + c] = next;
        next += count;
      }
    }
    if (t == threads - 1) cell_start_[cells] = next;
#pragma omp barrier
#pragma omp single
    {
      cell_particles_.resize(static_cast<std::size_t>(cell_start_[cells]));
      cell_position_.resize(static_cast<std::size_t>(cell_start_[cells]));
    }
    for (long i = first; i < last; ++i) {
      if (particle_cell_[i] < 0) continue;
      const long k = slot[particle_cell_[i]]++;
      cell_particles_[k] = static_cast<int>(i);
      cell_position_[k] = position[i];
    }
  }
}

// The weights of particle i's pairs, from `first` on, at these distances (in the row's order, by
// class), for each radius of use_radii() those closer than it: one kernel call per radius.
void NeighbourSearch::store_weights(long i, std::size_t first, const double* distance, std::size_t count) {
  for (std::size_t s = 0; s < weight_radius_.size(); ++s) {
    const double re = weight_radius_[s];
    const std::size_t closer = re >= radius_ ? count : inner_end_[inner_class(re)][i];
    kernel_->weights(distance, closer, re, weight_[s].data() + first);
  }
}

// Several blocks per thread, for threads that take them as they finish (fill).
void NeighbourSearch::Regions::prepare(std::size_t n) {
  begin.resize(n);
  end.resize(n);
  const std::size_t blocks = kBlocksPerThread * static_cast<std::size_t>(omp_get_max_threads());
  if (used.size() != blocks) {
    used.assign(blocks, 0);
    region.assign(blocks + 1, 0);
  }
}

void NeighbourSearch::Regions::size(const std::vector<std::size_t>& needed) {
  // 5 % room: neighbour counts drift slowly, so a region rarely has to grow.
  for (std::size_t t = 0; t < needed.size(); ++t) region[t + 1] = region[t] + needed[t] + needed[t] / 20 + 64;
}

// Blocks of particles, one per region: contiguous, so that each block's pairs stay in index order.
// row(i, k, limit, scratch) writes particle i's pairs from k on while below limit and returns k past
// the last of them (written or not). Shared among the threads as the particle loops are
// (loop_schedule.hpp): in contiguous runs of blocks where those are static, each run moved toward
// equal time from fill to fill (particle_shares.hpp: the pairs lie denser in some parts of the
// particle order than in others), so that most of a particle's pairs are written by the thread that
// reads them; else taken one by one as threads finish. Which thread fills a block does not change
// its pairs. False where some region was too small (list.used then says what each needs).
template <typename Row>
bool NeighbourSearch::fill(Regions& list, long n, Row row) {
  const long blocks = static_cast<long>(list.used.size());
  const bool in_runs = loops_share_statically();
  if (in_runs) list.shares.rebalance(blocks, omp_get_max_threads());
  bool fits = true;
#pragma omp parallel reduction(&& : fits)
  {
    RowScratch scratch;
    const auto fill_block = [&](long t) {
      const std::size_t limit = list.region[t + 1];
      std::size_t k = list.region[t];
      for (long i = n * t / blocks; i < n * (t + 1) / blocks; ++i) {
        list.begin[i] = k;
        k = row(i, k, limit, scratch);
        list.end[i] = k;
      }
      list.used[t] = k - list.region[t];
      fits = fits && k <= limit;
    };
    fill_each_block(list.shares, blocks, in_runs, fill_block);
  }
  return fits;
}

// The list of pairs and its weights at the sizes of pairs_.region: the fill that follows writes
// every pair, so the arrays need not keep their contents (and grow without holding old and new
// arrays at once: resize_discarding).
void NeighbourSearch::size_pairs() {
  pairs_.size(pairs_.used);
  resize_discarding(index_, pairs_.region.back());
  for (auto& w : weight_) resize_discarding(w, pairs_.region.back());
}

// A new Verlet list: the pairs closer than radius + skin at `position`, of the particles not lost,
// each particle's by index (found in cell order, then sorted); and in the same pass the pairs
// closer than radius (the list build() gives), from the same squared distances the filter would
// compute (filter_row), so that a build() that searches reads no pair twice.
// False where some region of either list was too small (their used then says what each needs).
bool NeighbourSearch::search_and_fill(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  const long n = static_cast<long>(position.size());
  const long blocks = static_cast<long>(verlet_.used.size());
  const bool in_runs = loops_share_statically();
  if (in_runs) verlet_.shares.rebalance(blocks, omp_get_max_threads());
  const double r2max = radius_ * radius_;
  bool fits = true;
#pragma omp parallel reduction(&& : fits)
  {
    RowScratch scratch;
    const auto fill_block = [&](long t) {
      const std::size_t limit = verlet_.region[t + 1], pair_limit = pairs_.region[t + 1];
      std::size_t k = verlet_.region[t], pk = pairs_.region[t];
      for (long i = n * t / blocks; i < n * (t + 1) / blocks; ++i) {
        verlet_.begin[i] = k;
        pairs_.begin[i] = pk;
        if (!has_pairs(type[i])) {
          no_pairs(i, pk);
        } else {
          auto& candidates = scratch.candidates;
          std::size_t m = 0;
          for_each_candidate(i, position[i], [&](int j, double r2, bool in_list) {
            if (m == candidates.size()) candidates.resize(2 * m + 64);
            candidates[m] = {j, r2};  // kept where in_list, else written over by the next
            m += static_cast<std::size_t>(in_list);
          });
          // By index: the order every later build() keeps (the class docs).
          std::sort(candidates.begin(), candidates.begin() + static_cast<long>(m),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
          if (scratch.index.size() < m) {
            scratch.index.resize(m);
            scratch.distance.resize(m);
          }
          std::size_t near = 0;
          for (std::size_t a = 0; a < m; ++a) {
            if (k + a < limit) verlet_index_[k + a] = candidates[a].first;
            scratch.index[near] = candidates[a].first;
            scratch.distance[near] = candidates[a].second;
            near += static_cast<std::size_t>(candidates[a].second < r2max);
          }
          k += m;
          const std::size_t kept = finish_row(i, scratch.index.data(), scratch.distance.data(), near, scratch);
          if (pk + kept <= pair_limit) {
            std::copy(scratch.index.data(), scratch.index.data() + kept, index_.data() + pk);
            store_weights(i, pk, scratch.distance.data(), kept);
          }
          pk += kept;
        }
        verlet_.end[i] = k;
        pairs_.end[i] = pk;
      }
      verlet_.used[t] = k - verlet_.region[t];
      pairs_.used[t] = pk - pairs_.region[t];
      fits = fits && k <= limit && pk <= pair_limit;
    };
    fill_each_block(verlet_.shares, blocks, in_runs, fill_block);
  }
  return fits;
}

void NeighbourSearch::search(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  const long n = static_cast<long>(position.size());
  bin_particles(position, type);
  verlet_.prepare(position.size());
  if (verlet_index_.size() < verlet_.region.back()) {
    verlet_.size(verlet_.used);
    resize_discarding(verlet_index_, verlet_.region.back());
  }
  if (!search_and_fill(position, type)) {
    verlet_.size(verlet_.used);
    resize_discarding(verlet_index_, verlet_.region.back());
    size_pairs();
    search_and_fill(position, type);
  }
  release_binning();
  search_position_.resize(position.size());
  const Vec3 nowhere = Vec3::Constant(std::nan(""));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) search_position_[i] = type[i] == ParticleType::lost ? nowhere : position[i];
  verlet_valid_ = true;
  ++searches_;
}

// Whether the Verlet list holds every pair closer than radius() at `position`: no particle that is
// not lost has moved half the skin since the search (less a margin far above the rounding of the
// distances: a pair closer than radius now was closer than radius + skin then), nor was lost then
// (its search position is NaN). Exact, one pass over the particles.
bool NeighbourSearch::verlet_holds(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) const {
  const double half = 0.5 * skin_ - 1e-9 * verlet_radius_;
  if (!verlet_valid_ || !(half > 0.0) || position.size() != search_position_.size()) return false;
  const double half2 = half * half;
  const long n = static_cast<long>(position.size());
  bool holds = true;
#pragma omp parallel for schedule(static) reduction(&& : holds)
  for (long i = 0; i < n; ++i) {
    if (type[i] != ParticleType::lost) holds = holds && (position[i] - search_position_[i]).squaredNorm() <= half2;
  }
  return holds;
}

// Particle i's pairs closer than radius() among its m Verlet pairs v, in the order of v, of the
// particles not lost, with the tests of the search on the same numbers (r^2 < radius^2, then r <
// radius): their indices into `out` (scratch.index where null), their distances into
// scratch.distance. The first test, a coin toss to the branch predictor, without a branch; the
// square roots of the pairs that pass it in packets (correctly rounded either way).
std::size_t NeighbourSearch::filter_row(const std::vector<Vec3>& position, const std::vector<ParticleType>& type,
                                        long i, const int* v, std::size_t m, int* out, RowScratch& scratch) {
  if (scratch.index.size() < m) {
    scratch.index.resize(m);
    scratch.distance.resize(m);
  }
  int* const index = out ? out : scratch.index.data();
  double* const distance = scratch.distance.data();
  const Vec3* const x = position.data();
  const double r2max = radius_ * radius_;
  std::size_t near = 0;
  const auto test = [&](int j, double r2) {
    index[near] = j;
    distance[near] = r2;
    near += static_cast<std::size_t>((type[j] != ParticleType::lost) & (r2 < r2max));
  };
  if (dimension_ == 2) {
    // (x_j - x_i).squaredNorm() sums x^2 + y^2, then z^2: + 0 changes no bit.
    const double xi = x[i][0], yi = x[i][1];
    for (std::size_t a = 0; a < m; ++a) {
      const int j = v[a];
      const double dx = x[j][0] - xi, dy = x[j][1] - yi;
      test(j, dx * dx + dy * dy);
    }
  } else {
    const Vec3 xi = x[i];
    for (std::size_t a = 0; a < m; ++a) {
      const int j = v[a];
      test(j, (x[j] - xi).squaredNorm());
    }
  }
  return finish_row(i, index, distance, near, scratch);
}

// The branch-free tests of filter_row and the square roots in packets, then r < re.
std::size_t NeighbourSearch::pairs_within(const std::vector<Vec3>& position, const std::vector<ParticleType>& type,
                                          std::size_t i, double re, int* index, double* distance) const {
  const double r2max = radius_ * radius_, limit = re < radius_ ? re : radius_;
  const Vec3 xi = position[i];
  std::size_t near = 0;
  for (std::size_t c = verlet_.begin[i]; c < verlet_.end[i]; ++c) {
    const int j = verlet_index_[c];
    const double r2 = (position[j] - xi).squaredNorm();  // filter_row's number (in 2D z adds 0)
    index[near] = j;
    distance[near] = r2;
    near += static_cast<std::size_t>((type[j] != ParticleType::lost) & (r2 < r2max));
  }
  Eigen::Map<Eigen::ArrayXd> r(distance, static_cast<Eigen::Index>(near));
  r = r.sqrt();
  std::size_t kept = 0;
  for (std::size_t a = 0; a < near; ++a) {
    index[kept] = index[a];
    distance[kept] = distance[a];
    kept += static_cast<std::size_t>(distance[a] < limit);
  }
  return kept;
}

// Particle i's near pairs (index, r^2 in distance, r^2 < radius^2) to those with r < radius, r in
// distance, ordered by the radii (order_by_radii): the square roots in packets (correctly rounded
// either way); r^2 just below radius^2 with r rounded up to radius is rare, and dropped as the cell
// search did. Returns how many are kept.
std::size_t NeighbourSearch::finish_row(long i, int* index, double* distance, std::size_t near, RowScratch& scratch) {
  Eigen::Map<Eigen::ArrayXd> r(distance, static_cast<Eigen::Index>(near));
  r = r.sqrt();
  std::size_t kept = 0;
  for (std::size_t a = 0; a < near; ++a) {
    if (distance[a] >= radius_) continue;
    index[kept] = index[a];
    distance[kept++] = distance[a];
  }
  order_by_radii(i, index, distance, kept, scratch);
  return kept;
}

// The row of a particle without pairs (has_pairs): empty at every radius. Returns k.
std::size_t NeighbourSearch::no_pairs(long i, std::size_t k) {
  for (auto& ends : inner_end_) ends[i] = 0;
  return k;
}

// Particle i's `count` pairs (index, r) by class: those closer than the smallest inner radius first,
// then those closer than the next, then the rest, each class in the order it had (a stable sort, one
// pass per class, without branches: which class a pair is in is a coin toss to the branch predictor);
// inner_end_ takes where each radius's pairs end.
void NeighbourSearch::order_by_radii(long i, int* index, double* distance, std::size_t count, RowScratch& scratch) {
  const std::size_t inner = inner_radius_.size();
  if (inner == 0) return;
  if (scratch.class_index.size() <= count) {  // one more: a pass writes past its class's last pair
    scratch.class_index.resize(count + 1);
    scratch.class_distance.resize(count + 1);
    scratch.pair_class.resize(count + 1);
  }
  for (std::size_t a = 0; a < count; ++a) {
    std::uint8_t c = 0;
    for (std::size_t s = 0; s < inner; ++s) c += static_cast<std::uint8_t>(!(distance[a] < inner_radius_[s]));
    scratch.pair_class[a] = c;
  }
  std::size_t placed = 0;
  for (std::size_t c = 0; c <= inner; ++c) {
    for (std::size_t a = 0; a < count; ++a) {
      scratch.class_index[placed] = index[a];
      scratch.class_distance[placed] = distance[a];
      placed += static_cast<std::size_t>(scratch.pair_class[a] == c);
    }
    if (c < inner) inner_end_[c][i] = static_cast<std::uint32_t>(placed);
  }
  std::copy(scratch.class_index.begin(), scratch.class_index.begin() + static_cast<long>(count), index);
  std::copy(scratch.class_distance.begin(), scratch.class_distance.begin() + static_cast<long>(count), distance);
}

namespace {
std::size_t listed(const std::vector<std::size_t>& begin, const std::vector<std::size_t>& end) {
  std::size_t sum = 0;
  for (std::size_t i = 0; i < begin.size(); ++i) sum += end[i] - begin[i];
  return sum;
}
}  // namespace

std::size_t NeighbourSearch::pair_count() const { return listed(pairs_.begin, pairs_.end); }
std::size_t NeighbourSearch::verlet_pair_count() const { return verlet_valid_ ? listed(verlet_.begin, verlet_.end) : 0; }

void NeighbourSearch::build(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  ++builds_;
  const long n = static_cast<long>(position.size());
  pairs_.prepare(position.size());
  for (auto& ends : inner_end_) ends.resize(position.size());
  if (index_.size() < pairs_.region.back() || (!weight_.empty() && weight_[0].size() < pairs_.region.back())) {
    size_pairs();
  }
  if (!verlet_holds(position, type)) {
    search(position, type);  // and the pairs with it
    return;
  }
  const auto row = [&](long i, std::size_t k, std::size_t limit, RowScratch& scratch) {
    if (!has_pairs(type[i])) return no_pairs(i, k);
    const int* const v = verlet_index_.data() + verlet_.begin[i];
    const std::size_t m = verlet_.end[i] - verlet_.begin[i];
    // Straight into the region where the whole Verlet row would fit, else by way of scratch.
    const bool direct = k + m <= limit;
    int* const out = direct ? index_.data() + k : nullptr;
    const std::size_t kept = filter_row(position, type, i, v, m, out, scratch);
    if (k + kept <= limit) {
      if (!direct) std::copy(scratch.index.data(), scratch.index.data() + kept, index_.data() + k);
      store_weights(i, k, scratch.distance.data(), kept);
    }
    return k + kept;
  };
  if (!fill(pairs_, n, row)) {
    size_pairs();
    fill(pairs_, n, row);
  }
}

// The binning is rebuilt by every search and read by nothing else: freed here, it is not held
// during the pressure solve, where the run's memory peaks (36 B per particle).
void NeighbourSearch::release_binning() {
  UninitialisedVector<int>().swap(cell_particles_);
  UninitialisedVector<Vec3>().swap(cell_position_);
  UninitialisedVector<long>().swap(particle_cell_);
  UninitialisedVector<long>().swap(block_slot_);
}

void NeighbourSearch::update_verlet_list(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  if (!verlet_holds(position, type)) build(position, type);
}

}  // namespace mps
