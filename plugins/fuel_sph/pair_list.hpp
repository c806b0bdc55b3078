#pragma once
// The pairs of particles within the kernel support plus a skin, found once and kept over the
// evaluations that follow while no pair can have come into the support unseen ([fuel.fuel_sph]
// neighbour_skin > 0), and summed once per pair instead of once from each end.
//
// Built from the particles packed in cell order (packed_particles.hpp): for each packed particle
// k, its partners j > k among its cell list candidates closer than 2h + skin, of which at least one
// is fluid (walls never pair with walls), in the candidates' order. The list holds while every
// pair's distance has changed by less than the skin since the build: 2 max_i |d_i - d_ref| < skin,
// with d_i a particle's displacement since then and d_ref that of the first particle, so that the
// tank's own translation, which moves every particle alike, never calls for a new list.
//
// One evaluation computes each pair's terms once (pair_terms.hpp): particle k adds them to its own
// sum and its partner j's at once. Two threads must then never add to one particle at the same
// time, so the first particles are taken in blocks of the cells of the build, in four colours:
// a block is `reach` rows of cells by 2 reach columns, and its pairs reach at most `reach` rows up
// and `reach` columns either side (partners j > k lie in k's row to the right or in the rows above,
// packed row by row), so two blocks of one colour, two bands or two block widths apart, add to
// disjoint sets of particles. The colours run one after the other and a block's particles in
// their order, so each particle's sum runs in one fixed order (set by the blocks, not by the
// threads): the result is the same bit for bit on any number of threads (as the gather's in
// SphEquations::sum is), though not the same as the gather's: the terms are added in another
// order.
#include "cell_list.hpp"
#include "packed_particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sloshwing::fuel_sph {

class PairList {
 public:
  // The pairs of `p` (packed in the order of `cells`) closer than `reach`. Cells must span at
  // least `reach` either side (CellList::build's cell size times reach).
  void build(const PackedParticles& p, const CellList& cells, double reach) {
    const std::size_t n = p.size();
    const double reach2 = reach * reach;
    const double *X = p.x.data(), *Y = p.y.data(), *FLUID = p.fluid.data();
    first_.assign(n + 1, 0);
    // Count, then fill, each particle's partners on all threads: each writes only its own rows, at
    // offsets from a running sum, so the list is the same whatever the number of threads.
    auto partners = [&](std::size_t k, auto&& take) {
      const bool fluid_k = FLUID[k] != 0.0;
      cells.for_each_row(X[k], Y[k], [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t j = std::max<std::uint32_t>(begin, static_cast<std::uint32_t>(k + 1)); j < end; ++j) {
          if (!fluid_k && FLUID[j] == 0.0) continue;
          const double dx = X[k] - X[j], dy = Y[k] - Y[j];
          if (dx * dx + dy * dy < reach2) take(j);
        }
      });
    };
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      std::uint32_t count = 0;
      partners(k, [&](std::uint32_t) { ++count; });
      first_[k + 1] = count;
    }
    for (std::size_t k = 0; k < n; ++k) first_[k + 1] += first_[k];
    partner_.resize(first_[n]);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      std::uint32_t at = first_[k];
      partners(k, [&](std::uint32_t j) { partner_[at++] = j; });
    }
    colour_blocks(cells);
    // Where the list was built, for moved_too_far().
    x0_.assign(p.x.begin(), p.x.end());
    y0_.assign(p.y.begin(), p.y.end());
  }

  // True when some pair may have come closer than the support since the build: twice the largest
  // displacement relative to the first particle's is at least `skin`.
  bool moved_too_far(const PackedParticles& p, double skin) const {
    const std::size_t n = p.size();
    if (n != x0_.size()) return true;
    if (n == 0) return false;
    const double rx = p.x[0] - x0_[0], ry = p.y[0] - y0_[0];
    double largest = 0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = p.x[k] - x0_[k] - rx, dy = p.y[k] - y0_[k] - ry;
      largest = std::max(largest, dx * dx + dy * dy);
    }
    return !(4.0 * largest < skin * skin);  // also true for NaN
  }

  std::size_t pairs() const { return partner_.size(); }
  // Partners of packed particle k: partner()[first()[k], first()[k + 1]).
  const std::vector<std::uint32_t>& first() const { return first_; }
  const std::vector<std::uint32_t>& partner() const { return partner_; }

  // The blocks of first particles, colour by colour: colour c's blocks are block_first()[c] to
  // block_first()[c + 1], block b's particles the packed ranges ranges()[range_first()[b],
  // range_first()[b + 1]) (one per row of cells, empty rows left out).
  static constexpr int kColours = 4;
  struct Range {
    std::uint32_t begin, end;
  };
  const std::vector<std::uint32_t>& block_first() const { return block_first_; }
  const std::vector<std::uint32_t>& range_first() const { return range_first_; }
  const std::vector<Range>& ranges() const { return ranges_; }

  // The colours dealt into `shares` shares, one a thread: share s of colour c is ranges()[f[i],
  // f[i + 1]) with i = c (shares + 1) + s, a run of the colour's blocks (neighbouring cells stay
  // in one core's cache) carrying an equal part of its pairs. Kept until the next build.
  const std::vector<std::uint32_t>& share_ranges(int shares) {
    if (shares == shares_dealt_) return share_first_;
    share_first_.resize(static_cast<std::size_t>(kColours * (shares + 1)));
    const std::vector<std::uint64_t>& before = pairs_before_block_;
    for (int colour = 0; colour < kColours; ++colour) {
      const std::uint32_t lo = block_first_[colour], hi = block_first_[colour + 1];
      for (int t = 0; t <= shares; ++t) {
        const std::uint64_t target =
            before[lo] + (before[hi] - before[lo]) * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(shares);
        const auto block =
            t == shares ? hi
                        : static_cast<std::uint32_t>(
                              std::lower_bound(before.begin() + lo, before.begin() + hi, target) - before.begin());
        share_first_[colour * (shares + 1) + t] = range_first_[block];
      }
    }
    shares_dealt_ = shares;
    return share_first_;
  }

 private:
  std::vector<std::uint32_t> first_, partner_;
  std::vector<std::uint32_t> block_first_, range_first_;
  std::vector<Range> ranges_;
  std::vector<std::uint64_t> pairs_before_block_;  // the pairs of the blocks before block b
  std::vector<std::uint32_t> share_first_;         // share_ranges() for shares_dealt_ shares
  int shares_dealt_ = 0;
  std::vector<double> x0_, y0_;

  // Colour (band parity, block parity) of bands of `reach` rows and blocks of 2 reach columns.
  void colour_blocks(const CellList& cells) {
    const int reach = cells.reach(), width = 2 * reach;
    const int bands = (cells.rows() + reach - 1) / reach, columns = (cells.columns() + width - 1) / width;
    block_first_.assign(1, 0);
    range_first_.assign(1, 0);
    ranges_.clear();
    for (int colour = 0; colour < kColours; ++colour) {
      for (int band = colour / 2; band < bands; band += 2)
        for (int column = colour % 2; column < columns; column += 2) {
          const int c_lo = column * width, c_hi = std::min(cells.columns(), c_lo + width) - 1;
          for (int r = band * reach; r < std::min(cells.rows(), (band + 1) * reach); ++r) {
            const auto [begin, end] = cells.row_range(c_lo, c_hi, r);
            if (begin < end) ranges_.push_back({begin, end});
          }
          if (ranges_.size() > range_first_.back()) range_first_.push_back(static_cast<std::uint32_t>(ranges_.size()));
        }
      block_first_.push_back(static_cast<std::uint32_t>(range_first_.size() - 1));
    }
    shares_dealt_ = 0;
    const std::size_t blocks = range_first_.size() - 1;
    pairs_before_block_.assign(blocks + 1, 0);
    for (std::size_t b = 0; b < blocks; ++b) {
      std::uint64_t pairs = 0;
      for (std::uint32_t r = range_first_[b]; r < range_first_[b + 1]; ++r)
        pairs += first_[ranges_[r].end] - first_[ranges_[r].begin];
      pairs_before_block_[b + 1] = pairs_before_block_[b] + pairs;
    }
  }
};

}  // namespace sloshwing::fuel_sph
