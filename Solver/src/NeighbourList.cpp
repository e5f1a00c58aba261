// SPDX-License-Identifier: GPL-3.0-or-later
#include "NeighbourList.h"

#include <algorithm>
#include <cmath>

namespace jointmesh::detail {

void NeighbourList::Build(const double* x, const double* y, const double* z, std::size_t n, double cutoff,
                          int threads, const char* listed) {
  start_.assign(n + 1, 0);
  index_.clear();
  if (n == 0) return;
  double lo[3] = {x[0], y[0], z[0]}, hi[3] = {x[0], y[0], z[0]};
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {x[i], y[i], z[i]};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  // Cell size >= cutoff; enlarged when the dense grid would be much bigger than the cloud.
  const double cap = 4.0 * static_cast<double>(n) + 4096.0;
  double h = cutoff;
  long long dim[3];
  for (int pass = 0; pass < 8; ++pass) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      dim[a] = std::max(1LL, static_cast<long long>(std::floor((hi[a] - lo[a]) / h)) + 1);
      cells *= static_cast<double>(dim[a]);
    }
    if (cells <= cap) break;
    h *= std::cbrt(cells / cap) * 1.01;
  }
  cell_ = h;
  const long long nx = dim[0], ny = dim[1], nz = dim[2];
  const std::size_t nCells = static_cast<std::size_t>(nx * ny * nz);
  const double inv = 1.0 / h;

  // Counting sort of the particles by cell.
  cellOf_.resize(n);
  cellStart_.assign(nCells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const long long cx = std::min(nx - 1, static_cast<long long>((x[i] - lo[0]) * inv));
    const long long cy = std::min(ny - 1, static_cast<long long>((y[i] - lo[1]) * inv));
    const long long cz = std::min(nz - 1, static_cast<long long>((z[i] - lo[2]) * inv));
    const int c = static_cast<int>((cz * ny + cy) * nx + cx);
    cellOf_[i] = c;
    ++cellStart_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
  sorted_.resize(n);
  {
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cellOf_[i])]++)] = static_cast<int>(i);
  }
  // Coordinates in cell order, so the candidate scan reads contiguous memory.
  xs_.resize(n);
  ys_.resize(n);
  zs_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>(sorted_[k]);
    xs_[k] = x[i];
    ys_[k] = y[i];
    zs_[k] = z[i];
  }

  const double cut2 = cutoff * cutoff;
  // Visits the candidates of particle i in a fixed order (cells by z, y, x; particles by index).
  auto visit = [&](std::size_t i, auto&& emit) {
    const long long c = cellOf_[i];
    const long long cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
    const double xi = x[i], yi = y[i], zi = z[i];
    for (long long zz = std::max(0LL, cz - 1); zz <= std::min(nz - 1, cz + 1); ++zz)
      for (long long yy = std::max(0LL, cy - 1); yy <= std::min(ny - 1, cy + 1); ++yy)
        for (long long xx = std::max(0LL, cx - 1); xx <= std::min(nx - 1, cx + 1); ++xx) {
          const std::size_t cc = static_cast<std::size_t>((zz * ny + yy) * nx + xx);
          for (int k = cellStart_[cc]; k < cellStart_[cc + 1]; ++k) {
            const std::size_t uk = static_cast<std::size_t>(k);
            const double dx = xs_[uk] - xi, dy = ys_[uk] - yi, dz = zs_[uk] - zi;
            if (dx * dx + dy * dy + dz * dz < cut2 && static_cast<std::size_t>(sorted_[uk]) != i)
              emit(sorted_[uk]);
          }
        }
  };
  // One pass: fixed chunks of particles append to their own buffer, then the buffers are
  // concatenated in chunk order (the result does not depend on the thread count).
  constexpr std::size_t kChunk = 1024;
  const long long nChunks = static_cast<long long>((n + kChunk - 1) / kChunk);
  if (buffers_.size() < static_cast<std::size_t>(nChunks)) buffers_.resize(static_cast<std::size_t>(nChunks));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long long c = 0; c < nChunks; ++c) {
    std::vector<int>& buf = buffers_[static_cast<std::size_t>(c)];
    buf.clear();
    const std::size_t end = std::min(n, static_cast<std::size_t>(c + 1) * kChunk);
    for (std::size_t i = static_cast<std::size_t>(c) * kChunk; i < end; ++i) {
      const std::size_t before = buf.size();
      if (listed == nullptr || listed[i]) visit(i, [&](int j) { buf.push_back(j); });
      start_[i + 1] = static_cast<int>(buf.size() - before);
    }
  }
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
  index_.resize(static_cast<std::size_t>(start_[n]));
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long c = 0; c < nChunks; ++c) {
    const std::vector<int>& buf = buffers_[static_cast<std::size_t>(c)];
    std::copy(buf.begin(), buf.end(), index_.begin() + start_[static_cast<std::size_t>(c) * kChunk]);
  }
}

}  // namespace jointmesh::detail
