// A STREAM-like memory-bandwidth probe (issue 27): the four kernels of McCalpin's STREAM (copy
// c = a, scale b = s c, add c = a + b, triad a = b + s c) over three double arrays far larger than
// the last-level cache, on the OpenMP threads OMP_NUM_THREADS gives. Prints one JSON object: the
// best of N repetitions of each kernel in GB/s (1e9 bytes), bytes counted the STREAM way (what the
// kernel names: 16 B an element for copy and scale, 24 B for add and triad; the write-allocate
// read of the destination is not counted).
//
// Why: mps_basic_benchmark.py divides each solver phase's modelled bytes by its time and reads the
// result against this triad figure, measured in the same run at the same thread count, to say how
// far a phase is from being bound by memory bandwidth.
//
// usage: stream_probe [--mib 64] [--repeat 10]   (MiB per array; exit 2 on a bad argument)
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

namespace {

struct Options {
  long mib = 64;
  int repeat = 10;
};

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i + 1 < argc; i += 2) {
    char* end = nullptr;
    long value = std::strtol(argv[i + 1], &end, 10);
    if (*end != '\0' || value <= 0) return false;
    if (std::strcmp(argv[i], "--mib") == 0) {
      options.mib = value;
    } else if (std::strcmp(argv[i], "--repeat") == 0) {
      options.repeat = static_cast<int>(value);
    } else {
      return false;
    }
  }
  return argc % 2 == 1;
}

// The time of one call of kernel over the whole arrays, in seconds.
template <class Kernel>
double timed(Kernel kernel) {
  double start = omp_get_wtime();
  kernel();
  return omp_get_wtime() - start;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    std::fprintf(stderr, "usage: stream_probe [--mib 64] [--repeat 10]\n");
    return 2;
  }
  const long n = options.mib * (1L << 20) / static_cast<long>(sizeof(double));
  // Plain new[] leaves the pages untouched; the parallel first touch below puts each thread's
  // static share of the arrays where that thread runs (the kernels use the same schedule).
  std::unique_ptr<double[]> a_store(new double[n]), b_store(new double[n]), c_store(new double[n]);
  double* a = a_store.get();
  double* b = b_store.get();
  double* c = c_store.get();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    a[i] = 1.0;
    b[i] = 2.0;
    c[i] = 0.0;
  }
  const double s = 3.0;

  const char* names[4] = {"copy", "scale", "add", "triad"};
  const double bytes[4] = {16.0 * n, 16.0 * n, 24.0 * n, 24.0 * n};
  double best[4];
  std::fill(best, best + 4, std::numeric_limits<double>::infinity());
  for (int r = 0; r < options.repeat; ++r) {
    // The kernels run in STREAM's order, so each reads what the one before wrote.
    best[0] = std::min(best[0], timed([&] {
#pragma omp parallel for schedule(static)
                         for (long i = 0; i < n; ++i) c[i] = a[i];
                       }));
    best[1] = std::min(best[1], timed([&] {
#pragma omp parallel for schedule(static)
                         for (long i = 0; i < n; ++i) b[i] = s * c[i];
                       }));
    best[2] = std::min(best[2], timed([&] {
#pragma omp parallel for schedule(static)
                         for (long i = 0; i < n; ++i) c[i] = a[i] + b[i];
                       }));
    best[3] = std::min(best[3], timed([&] {
#pragma omp parallel for schedule(static)
                         for (long i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
                       }));
  }

  // A checksum of the final arrays: it keeps the kernels' stores observable, and a wrong value
  // would mean the loops did not run as written. After r rounds every element of a, b and c is
  // the same number (growing 15-fold a round), so one element each is checked, to round-off (a
  // compiler may fuse the triad into an fma).
  double ea = 1.0, eb = 2.0, ec = 0.0;
  for (int r = 0; r < options.repeat; ++r) {
    ec = ea;
    eb = s * ec;
    ec = ea + eb;
    ea = eb + s * ec;
  }
  auto close = [](double x, double expected) { return std::abs(x - expected) <= 1e-12 * std::abs(expected); };
  const bool valid = close(a[n - 1], ea) && close(b[n / 2], eb) && close(c[0], ec);

  std::printf("{\"threads\": %d, \"array_mib\": %ld, \"elements\": %ld, \"repeat\": %d, \"valid\": %s, \"gb_per_s\": {",
              omp_get_max_threads(), options.mib, n, options.repeat, valid ? "true" : "false");
  for (int k = 0; k < 4; ++k) {
    std::printf("%s\"%s\": %.2f", k ? ", " : "", names[k], bytes[k] / best[k] / 1e9);
  }
  std::printf("}, \"best_s\": {");
  for (int k = 0; k < 4; ++k) {
    std::printf("%s\"%s\": %.6f", k ? ", " : "", names[k], best[k]);
  }
  std::printf("}}\n");
  return valid ? 0 : 1;
}
