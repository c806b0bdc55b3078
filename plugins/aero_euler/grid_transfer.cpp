#include "grid_transfer.hpp"

#include <stdexcept>

namespace sloshwing::aero_euler {

bool halves_to(int ni, int nj, int levels) {
  const int f = 1 << (levels - 1);
  return ni % f == 0 && nj % f == 0 && ni / f >= 8 && nj / f >= 2;
}

std::string halving_rule(int ni, int nj, int levels) {
  return std::to_string(levels) + " grids need cells_around and cells_normal divisible by " +
         std::to_string(1 << (levels - 1)) + ", with at least 8 x 2 cells on the coarsest grid; the grid has " +
         std::to_string(ni) + " x " + std::to_string(nj);
}

StructuredGrid coarsen(const StructuredGrid& fine) {
  if (fine.ni % 2 != 0 || fine.nj % 2 != 0) throw std::invalid_argument("coarsen: the grid needs even cell counts");
  StructuredGrid c;
  c.ni = fine.ni / 2;
  c.nj = fine.nj / 2;
  c.x.resize(static_cast<std::size_t>(c.ni) * (c.nj + 1));
  c.y.resize(c.x.size());
  for (int j = 0; j <= c.nj; ++j)
    for (int i = 0; i < c.ni; ++i) {
      c.x[c.node(i, j)] = fine.x[fine.node(2 * i, 2 * j)];
      c.y[c.node(i, j)] = fine.y[fine.node(2 * i, 2 * j)];
    }
  return c;
}

namespace {

// Calls visit(fine cell) for the four fine cells of coarse cell (I, J).
template <class Visit>
void for_children(const BodyMetrics& fine, int I, int J, Visit&& visit) {
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) visit(fine.cell(2 * I + a, 2 * J + b));
}

// Sizes `coarse` to the coarse grid of `fine` and sets each of its cells to what `from_children`
// makes of the four fine cells below it.
template <class FromChildren>
void restrict_cells(const BodyMetrics& fine, std::vector<Conserved>& coarse, FromChildren&& from_children) {
  const int ni = fine.ni / 2, nj = fine.nj / 2;
  coarse.resize(static_cast<std::size_t>(ni) * nj);
#pragma omp parallel for schedule(static)
  for (int J = 0; J < nj; ++J)
    for (int I = 0; I < ni; ++I) coarse[static_cast<std::size_t>(I + ni * J)] = from_children(I, J);
}

}  // namespace

void restrict_average(const BodyMetrics& fine, const std::vector<Conserved>& U, std::vector<Conserved>& coarse) {
  restrict_cells(fine, coarse, [&](int I, int J) {
    Conserved sum{0, 0, 0, 0};
    double area = 0;
    for_children(fine, I, J, [&](std::size_t c) {
      area += fine.area[c];
      for (int k = 0; k < 4; ++k) sum[k] += fine.area[c] * U[c][k];
    });
    for (int k = 0; k < 4; ++k) sum[k] /= area;
    return sum;
  });
}

void restrict_sum(const BodyMetrics& fine, const std::vector<Conserved>& R, std::vector<Conserved>& coarse) {
  restrict_cells(fine, coarse, [&](int I, int J) {
    Conserved sum{0, 0, 0, 0};
    for_children(fine, I, J, [&](std::size_t c) {
      for (int k = 0; k < 4; ++k) sum[k] += R[c][k];
    });
    return sum;
  });
}

void add_prolonged(const BodyMetrics& coarse, const std::vector<Conserved>& correction, const BodyMetrics& fine,
                   std::vector<Conserved>& U) {
  const int nj = coarse.nj;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < fine.nj; ++j)
    for (int i = 0; i < fine.ni; ++i) {
      // The parent, and the coarse neighbours on the side of this fine cell's centre.
      const int I = i / 2, J = j / 2;
      const int side_i = i % 2 == 0 ? I - 1 : I + 1;
      const int side_j = j % 2 == 0 ? J - 1 : J + 1;
      const bool inside_j = side_j >= 0 && side_j < nj;
      const double wj = inside_j ? 0.75 : 1.0;
      const Conserved& p = correction[coarse.cell(I, J)];
      const Conserved& si = correction[coarse.cell(side_i, J)];
      const Conserved& sj = correction[coarse.cell(I, inside_j ? side_j : J)];
      const Conserved& d = correction[coarse.cell(side_i, inside_j ? side_j : J)];
      Conserved& u = U[fine.cell(i, j)];
      for (int k = 0; k < 4; ++k) u[k] += wj * (0.75 * p[k] + 0.25 * si[k]) + (1 - wj) * (0.75 * sj[k] + 0.25 * d[k]);
    }
}

}  // namespace sloshwing::aero_euler
