// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/NeighbourList.h"

#include "core/ParallelErrors.h"

#include <algorithm>
#include <cmath>

#include <omp.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace jointmesh::detail {

namespace {

// In-place inclusive prefix sum of v[0, m), one block per thread in parallel (integers: the
// same result in any order). Two parallel loops over the blocks with the block totals summed
// in between (no barrier inside a region, so a failing body cannot leave a thread waiting).
void PrefixSum(int* v, std::size_t m, int threads) {
  constexpr std::size_t kSerial = 1 << 16;
  if (threads <= 1 || m < kSerial) {
    for (std::size_t k = 1; k < m; ++k) v[k] += v[k - 1];
    return;
  }
  const std::size_t blocks = static_cast<std::size_t>(threads);
  std::vector<int> total(blocks + 1, 0);
  const long long nb = static_cast<long long>(blocks);
  ParallelErrors errors;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long bi = 0; bi < nb; ++bi)
    errors.Run([&] {
      const std::size_t b = static_cast<std::size_t>(bi);
      const std::size_t k0 = m * b / blocks, k1 = m * (b + 1) / blocks;
      for (std::size_t k = k0 + 1; k < k1; ++k) v[k] += v[k - 1];
      if (k1 > k0) total[b + 1] = v[k1 - 1];
    });
  errors.Rethrow();
  for (std::size_t t = 1; t <= blocks; ++t) total[t] += total[t - 1];
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long bi = 0; bi < nb; ++bi)
    errors.Run([&] {
      const std::size_t b = static_cast<std::size_t>(bi);
      const std::size_t k0 = m * b / blocks, k1 = m * (b + 1) / blocks;
      for (std::size_t k = k0; k < k1; ++k) v[k] += total[b];
    });
  errors.Rethrow();
}

}  // namespace

void NeighbourList::SortByCell(const double* x, const double* y, const double* z, std::size_t n,
                               double cutoff, int threads) {
  const long long sn = static_cast<long long>(n);
  ParallelErrors bounds;
  double lx = x[0], ly = y[0], lz = z[0], hx = x[0], hy = y[0], hz = z[0];
#pragma omp parallel for schedule(static) num_threads(threads) reduction(min           \
                                                                         : lx, ly, lz) \
    reduction(max                                                                      \
              : hx, hy, hz)
  for (long long i = 0; i < sn; ++i) {
    bounds.Run([&] {  // min/max cannot throw; wrapped all the same, as every region is
      lx = std::min(lx, x[i]);
      ly = std::min(ly, y[i]);
      lz = std::min(lz, z[i]);
      hx = std::max(hx, x[i]);
      hy = std::max(hy, y[i]);
      hz = std::max(hz, z[i]);
    });
  }
  bounds.Rethrow();
  const double lo[3] = {lx, ly, lz}, hi[3] = {hx, hy, hz};
  // Cell size >= cutoff; enlarged when the dense grid would be much bigger than the cloud.
  const double cap = 4.0 * static_cast<double>(n) + 4096.0;
  double h = cutoff;
  for (int pass = 0; pass < 8; ++pass) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      dim_[a] = std::max(1LL, static_cast<long long>(std::floor((hi[a] - lo[a]) / h)) + 1);
      cells *= static_cast<double>(dim_[a]);
    }
    if (cells <= cap) break;
    h *= std::cbrt(cells / cap) * 1.01;
  }
  cell_ = h;
  const long long nx = dim_[0], ny = dim_[1], nz = dim_[2];
  const std::size_t nCells = static_cast<std::size_t>(nx * ny * nz);
  const double inv = 1.0 / h;

  // Counting sort by cell, stable (by index inside a cell). Only the counting is serial: it
  // gives every particle its rank inside its cell, so that the cells and the fill are parallel.
  cellOf_.resize(n);
  rank_.resize(n);
  ParallelErrors errors;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long i = 0; i < sn; ++i)
    errors.Run([&] {
      const long long cx = std::min(nx - 1, static_cast<long long>((x[i] - lo[0]) * inv));
      const long long cy = std::min(ny - 1, static_cast<long long>((y[i] - lo[1]) * inv));
      const long long cz = std::min(nz - 1, static_cast<long long>((z[i] - lo[2]) * inv));
      cellOf_[static_cast<std::size_t>(i)] = static_cast<int>((cz * ny + cy) * nx + cx);
    });
  errors.Rethrow();
  cellStart_.assign(nCells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) rank_[i] = cellStart_[static_cast<std::size_t>(cellOf_[i]) + 1]++;
  PrefixSum(cellStart_.data(), nCells + 1, threads);
  sorted_.resize(n);
  xs_.resize(n);
  ys_.resize(n);
  zs_.resize(n);
  // The coordinates are copied in sorted order, so the scan reads contiguous memory.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long i = 0; i < sn; ++i)
    errors.Run([&] {
      const std::size_t ui = static_cast<std::size_t>(i);
      const std::size_t k =
          static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(cellOf_[ui])] + rank_[ui]);
      sorted_[k] = static_cast<int>(i);
      xs_[k] = x[i];
      ys_[k] = y[i];
      zs_[k] = z[i];
    });
  errors.Rethrow();
}

void NeighbourList::Scan(double cutoff, int threads, const char* listed) {
  const double* radius = radius_;
  const double skin = skin_;
  const long long nx = dim_[0], ny = dim_[1], nz = dim_[2];
  const std::size_t nCells = static_cast<std::size_t>(nx * ny * nz);
  // Cell by cell (the particles of a cell share their candidates, which stay in L1), in chunks
  // of whole cells holding about kChunk particles; each chunk appends to its own buffer.
  constexpr int kChunk = 1024;
  chunkCell_.assign(1, 0);
  for (std::size_t c = 0; c < nCells; ++c)
    if (cellStart_[c + 1] - cellStart_[static_cast<std::size_t>(chunkCell_.back())] >= kChunk)
      chunkCell_.push_back(static_cast<int>(c + 1));
  if (chunkCell_.back() != static_cast<int>(nCells)) chunkCell_.push_back(static_cast<int>(nCells));
  const long long nChunks = static_cast<long long>(chunkCell_.size()) - 1;
  if (buffers_.size() < static_cast<std::size_t>(nChunks)) buffers_.resize(static_cast<std::size_t>(nChunks));
  const double cut2 = cutoff * cutoff;
  const int* cellStart = cellStart_.data();
  const int* sorted = sorted_.data();
  const double* xs = xs_.data();
  const double* ys = ys_.data();
  const double* zs = zs_.data();
  int* count = start_.data() + 1;
  int longest = 0;
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : longest) num_threads(threads)
  for (long long ch = 0; ch < nChunks; ++ch)
    errors.Run([&] {
      std::vector<int>& buf = buffers_[static_cast<std::size_t>(ch)];
      std::size_t used = 0;
      for (long long c = chunkCell_[static_cast<std::size_t>(ch)];
           c < chunkCell_[static_cast<std::size_t>(ch) + 1]; ++c) {
        const int k0 = cellStart[c], k1 = cellStart[c + 1];
        if (k0 == k1) continue;
        // The 27 cells around c as 9 runs of x-consecutive cells, which are consecutive in the
        // sorted order: the candidates come by cells in z, y, x order and by index inside a cell.
        const long long cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
        const long long x0 = std::max(0LL, cx - 1), x1 = std::min(nx - 1, cx + 1);
        int runBegin[9], runEnd[9], runs = 0, candidates = 0;
        for (long long zz = std::max(0LL, cz - 1); zz <= std::min(nz - 1, cz + 1); ++zz)
          for (long long yy = std::max(0LL, cy - 1); yy <= std::min(ny - 1, cy + 1); ++yy) {
            const long long row = (zz * ny + yy) * nx;
            const int b = cellStart[row + x0], e = cellStart[row + x1 + 1];
            if (b == e) continue;
            runBegin[runs] = b;
            runEnd[runs] = e;
            ++runs;
            candidates += e - b;
          }
        // Room for every candidate of the cell's particles (with radii: of the next particle, the
        // lists being far shorter than the candidates when the radii differ a lot).
        const std::size_t need =
            used + static_cast<std::size_t>(radius ? 1 : k1 - k0) * static_cast<std::size_t>(candidates);
        if (buf.size() < need) buf.resize(std::max(2 * buf.size(), need));
        int* out = buf.data();
        for (int ki = k0; ki < k1; ++ki) {
          if (listed != nullptr && !listed[sorted[ki]]) {
            count[sorted[ki]] = 0;
            continue;
          }
          if (radius != nullptr && buf.size() < used + static_cast<std::size_t>(candidates)) {
            buf.resize(std::max(2 * buf.size(), used + static_cast<std::size_t>(candidates)));
            out = buf.data();
          }
          const double xi = xs[ki], yi = ys[ki], zi = zs[ki];
          const std::size_t before = used;
          // Branch-free append (the test is unpredictable): every candidate is stored, and kept
          // only when it qualifies. The run holding ki itself is scanned in two parts around it,
          // so the loop needs no k != ki test (the same candidates in the same order).
          const double reach = radius ? radius[sorted[ki]] + skin : 0.0;
          auto scan = [&](int b, int e) {
            if (radius != nullptr) {
              for (int k = b; k < e; ++k) {
                const double dx = xs[k] - xi, dy = ys[k] - yi, dz = zs[k] - zi;
                const double contact = reach + radius[sorted[k]];
                out[used] = sorted[k];
                used += dx * dx + dy * dy + dz * dz < contact * contact;
              }
              return;
            }
            int k = b;
#if defined(__SSE2__)
            // Two candidates at a time (SSE2, every x86-64): the same products and sums as the
            // scalar test in each lane, so the same list.
            const __m128d vx = _mm_set1_pd(xi), vy = _mm_set1_pd(yi), vz = _mm_set1_pd(zi);
            const __m128d vCut2 = _mm_set1_pd(cut2);
            for (; k + 1 < e; k += 2) {
              const __m128d dx = _mm_sub_pd(_mm_loadu_pd(xs + k), vx);
              const __m128d dy = _mm_sub_pd(_mm_loadu_pd(ys + k), vy);
              const __m128d dz = _mm_sub_pd(_mm_loadu_pd(zs + k), vz);
              const __m128d d2 =
                  _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
              const unsigned in = static_cast<unsigned>(_mm_movemask_pd(_mm_cmplt_pd(d2, vCut2)));
              out[used] = sorted[k];
              used += in & 1u;
              out[used] = sorted[k + 1];
              used += in >> 1;
            }
#endif
            for (; k < e; ++k) {
              const double dx = xs[k] - xi, dy = ys[k] - yi, dz = zs[k] - zi;
              out[used] = sorted[k];
              used += dx * dx + dy * dy + dz * dz < cut2;
            }
          };
          for (int q = 0; q < runs; ++q) {
            if (runBegin[q] <= ki && ki < runEnd[q]) {
              scan(runBegin[q], ki);
              scan(ki + 1, runEnd[q]);
            } else {
              scan(runBegin[q], runEnd[q]);
            }
          }
          count[sorted[ki]] = static_cast<int>(used - before);
          longest = std::max(longest, count[sorted[ki]]);
        }
      }
      buf.resize(used);
    });
  errors.Rethrow();
  longest_ = static_cast<std::size_t>(longest);
}

void NeighbourList::Gather(int threads) {
  index_.resize(static_cast<std::size_t>(start_.back()));
  const long long nChunks = static_cast<long long>(chunkCell_.size()) - 1;
  ParallelErrors errors;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long ch = 0; ch < nChunks; ++ch)
    errors.Run([&] {
      // The buffer holds its particles' lists in sorted order.
      const int* src = buffers_[static_cast<std::size_t>(ch)].data();
      const int k0 = cellStart_[static_cast<std::size_t>(chunkCell_[static_cast<std::size_t>(ch)])];
      const int k1 = cellStart_[static_cast<std::size_t>(chunkCell_[static_cast<std::size_t>(ch) + 1])];
      for (int k = k0; k < k1; ++k) {
        const std::size_t i = static_cast<std::size_t>(sorted_[static_cast<std::size_t>(k)]);
        const int m = start_[i + 1] - start_[i];
        std::copy(src, src + m, index_.begin() + start_[i]);
        src += m;
      }
    });
  errors.Rethrow();
}

void NeighbourList::Build(const double* x, const double* y, const double* z, std::size_t n, double cutoff,
                          int threads, const char* listed) {
  start_.assign(n + 1, 0);
  if (n == 0) {
    index_.clear();
    longest_ = 0;
    return;
  }
  SortByCell(x, y, z, n, cutoff, threads);
  Scan(cutoff, threads, listed);
  PrefixSum(start_.data() + 1, n, threads);
  Gather(threads);
}

}  // namespace jointmesh::detail
