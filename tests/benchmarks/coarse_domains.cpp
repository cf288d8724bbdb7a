// The coarse solve by domains against one domain (coarse_solver_by_domains.hpp) on 3D blocks: the
// grid operators of tests/core/linear_solvers/grid_operator.hpp, factorised as one domain and as two (a team of
// two threads), then solved. Prints per block the unknowns n, the separator s, s^3 / n^2 (the
// header's fall-back test: above 4 one domain is kept) and the fastest of five factorisations and
// of five runs of ten solves, for each. Not a test: it asserts nothing.
//
// usage: coarse_domains [NX NY NZ ...]   (default: nine blocks of 864 to 27,000 unknowns, six of
//                                          them in docs/performance.md, "Tools";
//                                          exit 2 on a size that is not a positive integer)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "grid_operator.hpp"
#include "linear_solvers/coarse_solver_by_domains.hpp"

namespace {

struct Timing {
  int domains = 0;
  int separator = 0;
  double factorize_ms = 0.0;
  double solve_ms = 0.0;
};

template <typename Work>
double fastest_ms(int runs, Work work) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    work();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

Timing time_domains(const GridSystem& g, int domains) {
  mps::CoarseSolverByDomains solver;
  Timing timing;
  timing.factorize_ms = fastest_ms(5, [&] { solver.factorize(g.matrix, g.point, domains); });
  timing.domains = solver.domain_count();
  timing.separator = solver.separator_size();
  const std::vector<std::vector<double>> shares(2, std::vector<double>(g.matrix.rows(), 0.5));
  Eigen::VectorXd x(g.matrix.rows());
  timing.solve_ms = fastest_ms(5, [&] {
    mps::TeamBarrier barrier(2);
    for (int k = 0; k < 10; ++k) {
#pragma omp parallel num_threads(2)
      solver.solve_in_team(shares, x, barrier);
    }
  }) / 10.0;
  return timing;
}

int positive_size(const char* text) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || value < 1 || value > 1000) {
    std::fprintf(stderr, "coarse_domains: size '%s' must be an integer from 1 to 1000\n", text);
    std::exit(2);
  }
  return static_cast<int>(value);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int a = 1; a < argc; ++a) sizes.push_back(positive_size(argv[a]));
  if (sizes.empty()) sizes = {6, 12, 12, 12, 12, 12, 24, 12, 12, 48, 12, 12, 10, 20, 20, 20, 20, 20, 16, 24, 24, 40, 20, 20, 30, 30, 30};
  if (sizes.size() % 3 != 0) {
    std::fprintf(stderr, "coarse_domains: sizes come in threes (NX NY NZ), got %zu numbers\n", sizes.size());
    return 2;
  }
  std::printf("| block | n | s | s^3/n^2 | factorise 1 domain [ms] | 2 domains [ms] | ratio | solve 1 domain [ms] | 2 domains [ms] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t b = 0; b < sizes.size(); b += 3) {
    const GridSystem g = grid(sizes[b], sizes[b + 1], sizes[b + 2], 0.05);
    const Timing one = time_domains(g, 1), two = time_domains(g, 2);
    const double n = static_cast<double>(g.matrix.rows()), s = two.separator;
    std::printf("| %dx%dx%d | %.0f | %d | %.2f | %.2f | %.2f%s | %.2f | %.3f | %.3f |\n", sizes[b], sizes[b + 1],
                sizes[b + 2], n, two.separator, s * s * s / (n * n), one.factorize_ms, two.factorize_ms,
                two.domains == 2 ? "" : " (one domain)", one.factorize_ms / two.factorize_ms, one.solve_ms,
                two.solve_ms);
    std::fflush(stdout);
  }
  return 0;
}
