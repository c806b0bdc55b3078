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
// sums as it walks its partners, and keeps what they add to partner j in the pair's slot; a second
// pass then adds, for each particle, the slots of the pairs it is the partner of, in the order of
// k. Every particle's sum therefore runs in one fixed order, its own partners first and then the
// others, whatever the number of threads, so the result is the same bit for bit on any number of
// threads (as the gather's in SphEquations::sum is), though not the same as the gather's: the
// terms are added in another order.
#include "cell_list.hpp"
#include "packed_particles.hpp"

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
    // The pairs each particle is the partner of, in the order of k (a stable counting sort).
    incoming_first_.assign(n + 1, 0);
    for (std::uint32_t j : partner_) ++incoming_first_[j + 1];
    for (std::size_t k = 0; k < n; ++k) incoming_first_[k + 1] += incoming_first_[k];
    incoming_.resize(partner_.size());
    std::vector<std::uint32_t> fill(incoming_first_.begin(), incoming_first_.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      for (std::uint32_t e = first_[k]; e < first_[k + 1]; ++e) incoming_[fill[partner_[e]]++] = e;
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
  // The pairs (slots into partner()) that packed particle j is the partner of: incoming()[
  // incoming_first()[j], incoming_first()[j + 1]), in ascending order of their first particle.
  const std::vector<std::uint32_t>& incoming_first() const { return incoming_first_; }
  const std::vector<std::uint32_t>& incoming() const { return incoming_; }

 private:
  std::vector<std::uint32_t> first_, partner_, incoming_first_, incoming_;
  std::vector<double> x0_, y0_;
};

}  // namespace sloshwing::fuel_sph
