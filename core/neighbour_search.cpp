#include "neighbour_search.hpp"

#include <cmath>

namespace mps {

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

template <typename Visit>
void NeighbourSearch::for_each_candidate(const std::vector<Vec3>& position, std::size_t i,
                                         Visit visit) const {
  const long home = particle_cell_[i];
  const long cx = home % cells_[0];
  const long cy = (home / cells_[0]) % cells_[1];
  const long cz = home / (cells_[0] * cells_[1]);
  const long dz_reach = dimension_ == 3 ? 1 : 0;
  const double r2max = radius_ * radius_;
  for (long dz = -dz_reach; dz <= dz_reach; ++dz) {
    const long z = cz + dz;
    if (z < 0 || z >= cells_[2]) continue;
    for (long dy = -1; dy <= 1; ++dy) {
      const long y = cy + dy;
      if (y < 0 || y >= cells_[1]) continue;
      for (long dx = -1; dx <= 1; ++dx) {
        const long x = cx + dx;
        if (x < 0 || x >= cells_[0]) continue;
        const long cell = (z * cells_[1] + y) * cells_[0] + x;
        for (long k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const int j = cell_particles_[k];
          if (static_cast<std::size_t>(j) == i) continue;
          const double r2 = (position[j] - position[i]).squaredNorm();
          if (r2 < r2max) visit(j, r2);
        }
      }
    }
  }
}

void NeighbourSearch::build(const std::vector<Vec3>& position, const std::vector<ParticleType>& type) {
  const std::size_t n = position.size();
  particle_cell_.resize(n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  // Counting sort of particles by cell: particles of one cell are contiguous.
  for (std::size_t i = 0; i < n; ++i) {
    particle_cell_[i] = type[i] == ParticleType::lost ? -1 : cell_of(position[i]);
    if (particle_cell_[i] >= 0) ++cell_start_[particle_cell_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_particles_.resize(static_cast<std::size_t>(cell_start_.back()));
  std::vector<long> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (particle_cell_[i] >= 0) cell_particles_[fill[particle_cell_[i]]++] = static_cast<int>(i);
  }

  offset_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < static_cast<long>(n); ++i) {
    std::size_t count = 0;
    if (particle_cell_[i] >= 0) for_each_candidate(position, i, [&](int, double) { ++count; });
    offset_[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
  index_.resize(offset_[n]);
  distance_.resize(offset_[n]);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < static_cast<long>(n); ++i) {
    if (particle_cell_[i] < 0) continue;
    std::size_t k = offset_[i];
    for_each_candidate(position, i, [&](int j, double r2) {
      index_[k] = j;
      distance_[k] = std::sqrt(r2);
      ++k;
    });
  }
}

void NeighbourSearch::refresh_distances(const std::vector<Vec3>& position) {
  const long n = static_cast<long>(offset_.size()) - 1;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    for (std::size_t k = offset_[i]; k < offset_[i + 1]; ++k) distance_[k] = (position[index_[k]] - position[i]).norm();
  }
}

}  // namespace mps
