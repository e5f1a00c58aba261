// SPDX-License-Identifier: GPL-3.0-or-later
// A STREAM-like triad, a[i] = b[i] + s c[i], for the relaxer's roofline (docs/RELAXATION.md):
// the bandwidth this machine gives 1 and 2 threads, for arrays far larger than the caches (DRAM)
// and for arrays that fit in the last-level cache. Written here rather than taken from STREAM
// itself: the figure needed is one loop, and the project copies no code from other projects.
// Counts 24 bytes per element (two reads, one write; the write-allocate read is not counted, as
// STREAM does not count it). Best of `repeats` runs, as STREAM reports.
// Usage: BenchStream [megabytes per array = 128] [repeats = 10] [threads... = 1 2]
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double Triad(std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c, int threads,
             int repeats) {
  const long long n = static_cast<long long>(a.size());
  const double s = 3.0;
  double best = 1e300;
  for (int rep = 0; rep < repeats; ++rep) {
    const double t0 = omp_get_wtime();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long long i = 0; i < n; ++i)
      a[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)] + s * c[static_cast<std::size_t>(i)];
    best = std::min(best, omp_get_wtime() - t0);
  }
  return 24.0 * static_cast<double>(n) / best;
}

// Median wall time of an empty `parallel for` over `threads` units.
double EmptyRegion(int threads) {
  std::vector<double> t(2000);
  volatile int sink = 0;
  for (double& ti : t) {
    const double t0 = omp_get_wtime();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int k = 0; k < threads; ++k) sink = sink + k;
    ti = omp_get_wtime() - t0;
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const double mb = argc > 1 ? std::atof(argv[1]) : 128.0;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 10;
  std::vector<int> threads;
  for (int i = 3; i < argc; ++i) threads.push_back(std::atoi(argv[i]));
  if (threads.empty()) threads = {1, 2};
  const std::size_t n = static_cast<std::size_t>(mb * 1024.0 * 1024.0 / 8.0);
  for (int t : threads) {
    // First touch by the same static schedule as the triad, so pages sit near their thread.
    std::vector<double> a(n), b(n), c(n);
    const long long sn = static_cast<long long>(n);
#pragma omp parallel for schedule(static) num_threads(t)
    for (long long i = 0; i < sn; ++i) {
      a[static_cast<std::size_t>(i)] = 0.0;
      b[static_cast<std::size_t>(i)] = 1.0;
      c[static_cast<std::size_t>(i)] = 2.0;
    }
    const double bw = Triad(a, b, c, t, repeats);
    std::printf("triad, %.1f MB per array, threads %d: %.2f GB/s (best of %d; check %g)\n", mb, t, 1e-9 * bw,
                repeats, a[n / 2]);
  }
  for (int t : threads)
    std::printf("empty parallel loop, threads %d: %.1f us (median)\n", t, 1e6 * EmptyRegion(t));
  return 0;
}
