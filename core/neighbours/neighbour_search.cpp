#include "neighbours/neighbour_search.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "parallel/loop_schedule.hpp"
#include "parallel/resize_discarding.hpp"

namespace mps {

namespace {
// Enough blocks that a thread that finishes early takes more, and that the runs of blocks of the
// threads can be balanced to a few per cent, few enough that the room each region keeps (64 pairs)
// stays small.
constexpr std::size_t kBlocksPerThread = 32;
}  // namespace

void NeighbourSearch::configure(const Vec3& domain_min, const Vec3& domain_max, double radius,
                                int dimension) {
  dimension_ = dimension;
  radius_ = radius;
  origin_ = domain_min;
  for (int a = 0; a < 3; ++a) {
    const double extent = domain_max[a] - domain_min[a];
    cells_[a] = (a < dimension) ? std::max(1L, static_cast<long>(std::ceil(extent / radius))) : 1L;
  }
  cell_start_.assign(static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2] + 1), 0);
}

void NeighbourSearch::cache_weights(const Kernel& kernel, const std::vector<double>& radii) {
  kernel_ = &kernel;
  weight_radius_.clear();
  for (double re : radii) {
    if (std::find(weight_radius_.begin(), weight_radius_.end(), re) == weight_radius_.end()) {
      weight_radius_.push_back(re);
    }
  }
  weight_.assign(weight_radius_.size(), {});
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

// Visits the candidates with r^2 below the radius squared, in cell order, which within a cell is index
// order: the pair list has the order of the two-pass search it replaced, so sums over it repeat.
template <typename Visit>
void NeighbourSearch::for_each_candidate(std::size_t i, const Vec3& xi, Visit visit) const {
  const long home = particle_cell_[i];
  const long cx = home % cells_[0];
  const long cy = (home / cells_[0]) % cells_[1];
  const long cz = home / (cells_[0] * cells_[1]);
  const long dz_reach = dimension_ == 3 ? 1 : 0;
  const double r2max = radius_ * radius_;
  const long x_first = std::max(0L, cx - 1);
  const long x_last = std::min(cells_[0] - 1, cx + 1);
  for (long dz = -dz_reach; dz <= dz_reach; ++dz) {
    const long z = cz + dz;
    if (z < 0 || z >= cells_[2]) continue;
    for (long dy = -1; dy <= 1; ++dy) {
      const long y = cy + dy;
      if (y < 0 || y >= cells_[1]) continue;
      // The (up to) three cells of a row follow each other in the cell order: one run of candidates.
      const long row = (z * cells_[1] + y) * cells_[0];
      for (long k = cell_start_[row + x_first]; k < cell_start_[row + x_last + 1]; ++k) {
        const double r2 = (cell_position_[k] - xi).squaredNorm();
        if (r2 < r2max && static_cast<std::size_t>(cell_particles_[k]) != i) visit(cell_particles_[k], r2);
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

// The weights of the pairs from `first` on at these distances, for each cached radius: one kernel
// call per particle and radius.
void NeighbourSearch::store_weights(std::size_t first, const std::vector<double>& distance) {
  for (std::size_t s = 0; s < weight_radius_.size(); ++s) {
    kernel_->weights(distance.data(), distance.size(), weight_radius_[s], weight_[s].data() + first);
  }
}

// Blocks of particles, one per region: contiguous, so that each block's pairs stay in index order.
// Shared among the threads as the particle loops are (loop_schedule.hpp): in contiguous runs of
// blocks where those are static, each run moved toward equal time from build to build
// (particle_shares.hpp: the pairs lie denser in some parts of the particle order than in others), so
// that most of a particle's pairs are written by the thread that reads them; else taken one by one
// as threads finish. Which thread fills a block does not change its pairs.
bool NeighbourSearch::fill_regions(const std::vector<Vec3>& position) {
  const long n = static_cast<long>(position.size());
  const long blocks = static_cast<long>(used_.size());
  const bool in_runs = loops_share_statically();
  if (in_runs) block_shares_.rebalance(blocks, omp_get_max_threads());
  bool fits = true;
#pragma omp parallel reduction(&& : fits)
  {
    std::vector<double> distance;  // of particle i's pairs
    const auto fill_block = [&](long t) {
      const std::size_t limit = region_[t + 1];
      std::size_t k = region_[t];
      for (long i = n * t / blocks; i < n * (t + 1) / blocks; ++i) {
        begin_[i] = k;
        distance.clear();
        if (particle_cell_[i] >= 0) {
          for_each_candidate(i, position[i], [&](int j, double r2) {
            // The operators' own test r < re: at re = radius() every listed pair passes it (within()).
            const double r = std::sqrt(r2);
            if (r >= radius_) return;
            if (k < limit) {
              index_[k] = j;
              distance.push_back(r);
            }
            ++k;
          });
        }
        end_[i] = k;
        if (k <= limit) store_weights(begin_[i], distance);
      }
      used_[t] = k - region_[t];
      fits = fits && k <= limit;
    };
    if (in_runs) {
      block_shares_.run_own_range(blocks, [&](long first, long last) {
        for (long b = first; b < last; ++b) fill_block(b);
      });
    } else {
#pragma omp for schedule(dynamic, 1)
      for (long t = 0; t < blocks; ++t) fill_block(t);
    }
  }
  return fits;
}

void NeighbourSearch::size_regions(const std::vector<std::size_t>& used) {
  // 5 % room: neighbour counts drift slowly, so a region rarely has to grow (and then without
  // holding old and new arrays at once: resize_discarding).
  for (std::size_t t = 0; t < used.size(); ++t) region_[t + 1] = region_[t] + used[t] + used[t] / 20 + 64;
  // The fill that follows writes every pair: the arrays need not keep their contents.
  resize_discarding(index_, region_.back());
  for (auto& w : weight_) resize_discarding(w, region_.back());
}

void NeighbourSearch::build(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  const std::size_t n = position.size();
  bin_particles(position, type);
  begin_.resize(n);
  end_.resize(n);
  // Several blocks per thread, for threads that take them as they finish (fill_regions).
  const std::size_t blocks = kBlocksPerThread * static_cast<std::size_t>(omp_get_max_threads());
  if (used_.size() != blocks) {
    used_.assign(blocks, 0);
    region_.assign(blocks + 1, 0);
  }
  if (index_.size() < region_.back() || (!weight_.empty() && weight_[0].size() < region_.back())) {
    size_regions(used_);
  }
  if (!fill_regions(position)) {
    size_regions(used_);
    fill_regions(position);
  }
  release_binning();
}

// The binning is rebuilt by every build() and read by nothing else: freed here, it is not held
// during the pressure solve, where the run's memory peaks (36 B per particle).
void NeighbourSearch::release_binning() {
  UninitialisedVector<int>().swap(cell_particles_);
  UninitialisedVector<Vec3>().swap(cell_position_);
  UninitialisedVector<long>().swap(particle_cell_);
  UninitialisedVector<long>().swap(block_slot_);
}

void NeighbourSearch::refresh(const std::vector<Vec3>& position) {
  const long n = static_cast<long>(begin_.size());
#pragma omp parallel
  {
    std::vector<double> distance;  // of particle i's pairs that stay
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      std::size_t kept = begin_[i];  // the pairs still closer than the radius move up, in order
      distance.clear();
      for (std::size_t k = begin_[i]; k < end_[i]; ++k) {
        const int j = index_[k];
        const double r = pair_distance(position, i, j);
        if (r >= radius_) continue;
        index_[kept++] = j;
        distance.push_back(r);
      }
      end_[i] = kept;
      store_weights(begin_[i], distance);
    }
  }
}

}  // namespace mps
