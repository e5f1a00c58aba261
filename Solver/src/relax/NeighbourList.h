// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the solver: the relaxer's Verlet neighbour list, built from a static cell grid.

#include <cstddef>
#include <vector>

namespace jointmesh::detail {

/// For every particle i, the particles j != i closer than `cutoff`, in CSR form:
/// neighbours [start[i], start[i+1]) of `index`. Built from a cell grid of cells >= cutoff (the
/// 27 cells around a particle's cell are searched), filled by a counting sort; each list holds
/// its particles by cells in z, y, x order and by index inside a cell, so it depends only on the
/// positions, never on the thread count.
class NeighbourList {
 public:
  /// Builds from #N positions (x, y, z arrays). Cells are enlarged when the box holds more than
  /// 4 N + 4096 of them, so memory stays linear in N for sparse (planar) clouds. With `listed`
  /// (#N flags), only the particles flagged get a list (the others an empty one), but every
  /// particle can appear in a list.
  void Build(const double* x, const double* y, const double* z, std::size_t n, double cutoff, int threads,
             const char* listed = nullptr);
  /// For the next builds: with `radius` (#N, a radius per particle: the Paper method's size
  /// field; nullptr = off, the default) a pair is listed when closer than r_i + r_j + `skin`
  /// (Build's `cutoff` >= 2 r_max + skin sizes the cells).
  void SetRadii(const double* radius, double skin) {
    radius_ = radius;
    skin_ = skin;
  }

  const std::vector<int>& Start() const { return start_; }
  const std::vector<int>& Index() const { return index_; }
  double CellSize() const { return cell_; }
  /// The longest list's length.
  std::size_t Longest() const { return longest_; }

 private:
  // The grid (cell_, dim_) and the particles sorted by cell (cellStart_, sorted_, xs_ ys_ zs_).
  void SortByCell(const double* x, const double* y, const double* z, std::size_t n, double cutoff,
                  int threads);
  // Every (listed) particle's neighbour count (in start_[i + 1]) and list (in its chunk's buffer).
  void Scan(double cutoff, int threads, const char* listed);
  // The buffers' lists to their particles' places in index_ (start_ already summed).
  void Gather(int threads);

  std::vector<int> start_, index_;
  long long dim_[3] = {1, 1, 1};
  double cell_ = 0.0;
  std::size_t longest_ = 0;
  const double* radius_ = nullptr;
  double skin_ = 0.0;
  std::vector<int> cellOf_, rank_, cellStart_, sorted_;
  std::vector<double> xs_, ys_, zs_;  // coordinates in sorted order
  std::vector<int> chunkCell_;        // first cell of each scan chunk, and the end
  std::vector<std::vector<int>> buffers_;
};

}  // namespace jointmesh::detail
