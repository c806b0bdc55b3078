#pragma once
// Neighbour search by cell lists: particles are binned into square cells, and every neighbour of
// a particle within `reach` cells' distance lies in the (2 reach + 1)^2 cells around its own.
// Binning is a counting sort (O(n), stable), which also yields the order used to renumber
// particles cell by cell so that neighbours sit close together in memory. Cells are numbered row
// by row, so the cells of one row around a particle are contiguous in that order: a search visits
// 2 reach + 1 contiguous ranges, which the pair loops read as packed arrays.
//
// The grid covers a given box (the tank's bounding box at the current pose, with a margin).
// Points outside it, including non-finite ones, are clamped into the edge cells: clamping never
// moves a point farther (in cells) from a point inside, so no pair inside the box is lost, and the
// distance test rejects the false candidates. A runaway particle therefore cannot make the grid
// explode in size; the solver reports it as an instability instead.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <sloshwing/toolkit/tank_geometry.hpp>

namespace sloshwing::fuel_sph {

// The particles' bounding boxes are the toolkit's Box.
using sloshwing::Box;

class CellList {
 public:
  // Bins n points into cells of side `cell_size`; searches span `reach` cells either side, so they
  // find every pair closer than reach * cell_size.
  void build(const double* x, const double* y, std::size_t n, double cell_size, const Box& domain, int reach = 1) {
    inv_cell_ = 1.0 / cell_size;
    reach_ = reach;
    x0_ = domain.x_min;
    y0_ = domain.y_min;
    nx_ = std::max(1, static_cast<int>(std::ceil((domain.x_max - domain.x_min) * inv_cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((domain.y_max - domain.y_min) * inv_cell_)));
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    cell_of_.resize(n);
    cell_start_.resize(cells + 1);
    sorted_.resize(n);
    // A stable counting sort on all threads: each counts the cells of its own contiguous slice of
    // the points, and writes them after those of the slices before it, so the order is the serial
    // one (ascending index within a cell) whatever the number of threads.
#pragma omp parallel
    {
      int threads = 1, t = 0;
#ifdef _OPENMP
      threads = omp_get_num_threads();
      t = omp_get_thread_num();
#endif
#pragma omp single
      counts_.assign(static_cast<std::size_t>(threads) * cells, 0);
      std::uint32_t* mine = counts_.data() + static_cast<std::size_t>(t) * cells;
      const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
      for (std::size_t i = lo; i < hi; ++i) {
        cell_of_[i] = static_cast<std::uint32_t>(cell_index(column_of(x[i]), row_of(y[i])));
        ++mine[cell_of_[i]];
      }
#pragma omp barrier
#pragma omp single
      {
        // Each thread's count of a cell becomes the position of its first point there.
        std::uint32_t total = 0;
        for (std::size_t c = 0; c < cells; ++c) {
          cell_start_[c] = total;
          for (int k = 0; k < threads; ++k) {
            std::uint32_t& count = counts_[static_cast<std::size_t>(k) * cells + c];
            const std::uint32_t here = count;
            count = total;
            total += here;
          }
        }
        cell_start_[cells] = total;
      }
      for (std::size_t i = lo; i < hi; ++i) sorted_[mine[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
  }

  // Particle indices cell by cell (row-major cells, ascending index within a cell).
  const std::vector<std::uint32_t>& order() const { return sorted_; }

  // Calls visit(begin, end) for each row of cells around (x, y): the candidates are the particles
  // order()[begin, end). Always the same rows in the same order, so sums over neighbours do not
  // depend on how the work is split among threads.
  template <class Visit>
  void for_each_row(double x, double y, Visit&& visit) const {
    const int cx = column_of(x), cy = row_of(y);
    const int c_lo = std::max(0, cx - reach_), c_hi = std::min(nx_ - 1, cx + reach_);
    for (int r = std::max(0, cy - reach_); r <= std::min(ny_ - 1, cy + reach_); ++r)
      visit(cell_start_[cell_index(c_lo, r)], cell_start_[cell_index(c_hi, r) + 1]);
  }

  // Calls visit(j) for every particle j in the cells around (x, y), in the order of for_each_row.
  template <class Visit>
  void for_each_candidate(double x, double y, Visit&& visit) const {
    for_each_row(x, y, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t p = begin; p != end; ++p) visit(sorted_[p]);
    });
  }

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  int reach() const { return reach_; }
  // Positions in order() of the particles in the cells c_lo to c_hi (inclusive) of row r.
  std::pair<std::uint32_t, std::uint32_t> row_range(int c_lo, int c_hi, int r) const {
    return {cell_start_[cell_index(c_lo, r)], cell_start_[cell_index(c_hi, r) + 1]};
  }

 private:
  int column_of(double x) const { return clamp_cell((x - x0_) * inv_cell_, nx_); }
  int row_of(double y) const { return clamp_cell((y - y0_) * inv_cell_, ny_); }
  static int clamp_cell(double c, int n) {
    if (!(c >= 0)) return 0;  // also catches NaN
    if (!(c < n)) return n - 1;
    return static_cast<int>(c);
  }
  std::size_t cell_index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
  }

  double inv_cell_ = 1, x0_ = 0, y0_ = 0;
  int nx_ = 1, ny_ = 1, reach_ = 1;
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_, counts_, sorted_;
};

}  // namespace sloshwing::fuel_sph
