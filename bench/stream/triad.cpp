// A STREAM-like triad, a[i] = b[i] + 3·c[i], for the memory bandwidth the step is
// measured against (docs/performance.md, issue 17): 24 bytes an element moved (two
// reads, one write; the write's read for ownership not counted, as STREAM does not).
// Best of 10 passes, from memory (3 arrays of 160 MB) and from cache (3 of 160 kB),
// on one thread and on all of OpenMP's.
//   g++ -O2 -march=native -fopenmp bench/stream/triad.cpp -o triad && ./triad
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace {

double best_gb_per_s(std::size_t n, int threads) {
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const int passes = n > 1'000'000 ? 10 : 10'000;
  double best = 0.0;
  for (int round = 0; round < 10; ++round) {
    const auto start = std::chrono::steady_clock::now();
    for (int pass = 0; pass < passes / 10 + 1; ++pass) {
#pragma omp parallel for num_threads(threads) schedule(static)
      for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::max(best, 24.0 * static_cast<double>(n) * (passes / 10 + 1) / s / 1e9);
  }
  if (a[n / 2] != 7.0) std::printf("wrong result\n");
  return best;
}

}  // namespace

int main() {
  const int all = omp_get_max_threads();
  for (int threads : {1, all}) {
    std::printf("triad, %d thread(s): memory (3 × 160 MB) %.2f GB/s, cache (3 × 160 kB) %.2f GB/s\n", threads,
                best_gb_per_s(20'000'000, threads), best_gb_per_s(20'000, threads));
    if (all == 1) break;
  }
}
