// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the solver: the relaxer's Verlet neighbour list, built from a static cell grid.

#include <cstddef>
#include <vector>

namespace jointmesh::detail {

/// For every particle i, the particles j != i closer than `cutoff`, in CSR form:
/// neighbours [start[i], start[i+1]) of `index`. Built from a cell grid of cells >= cutoff (the
/// 27 cells around a particle's cell are searched), filled by a counting sort; the order of each
/// list depends only on the positions, never on the thread count.
class NeighbourList {
 public:
  /// Builds from #N positions (x, y, z arrays). Cells are enlarged when the box holds more than
  /// 4 N + 4096 of them, so memory stays linear in N for sparse (planar) clouds. With `listed`
  /// (#N flags), only the particles flagged get a list (the others an empty one), but every
  /// particle can appear in a list.
  void Build(const double* x, const double* y, const double* z, std::size_t n, double cutoff, int threads,
             const char* listed = nullptr);

  const std::vector<int>& Start() const { return start_; }
  const std::vector<int>& Index() const { return index_; }
  double CellSize() const { return cell_; }

 private:
  std::vector<int> start_, index_;
  std::vector<int> cellOf_, cellStart_, sorted_;
  std::vector<std::vector<int>> buffers_;
  std::vector<double> xs_, ys_, zs_;
  double cell_ = 0.0;
};

}  // namespace jointmesh::detail
