#pragma once
// The right-hand sides of the paper's Eqs. 15 and 16 for every particle, as sums over the
// neighbours found by a cell list:
//
//   du_i/dt  = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij                     (pressure)
//              + sum_j m_j nu (rho_i + rho_j)/(rho_i rho_j) x_ij.grad_i W_ij
//                      / (|x_ij|^2 + 0.001 h^2) u_ij                         (Morris viscosity)
//              + g
//   drho_i/dt = sum_j m_j u_ij . grad_i W_ij                                       (continuity)
//              + delta h c0 sum_j psi_ij (x_ji . grad_i W_ij)/|x_ij|^2 m_j/rho_j  (delta-SPH)
//
// The regulariser 0.001 h^2 is the one printed in the paper's Eq. 15 (Morris et al. 1997 used
// 0.01 h^2; the term only guards against r -> 0, and particles never come that close).
//
// Density diffusion (optional, delta > 0) is Molteni & Colagrossi's (2009) term with
// psi_ij = 2 (rho_j - rho_i) less its hydrostatic part, as Fourtakas et al. (2019) propose, so that
// a liquid at rest under gravity is not diffused out of equilibrium: the hydrostatic density
// difference rho_j - rho_i = rho0 g (y_i - y_j) / c0^2 (linearised Tait) is subtracted. It acts
// between fluid particles only (wall densities are not smoothed into the fluid).
//
// Wall particles take part as neighbours of the fluid with their own pressure: from their own
// density, which integrates the same continuity equation (the "dynamic" model, Crespo et al.
// 2007), or extrapolated from the fluid (the "extrapolated" model, wall_pressure.hpp). For a
// wall particle i the same pair terms, summed over its fluid neighbours, give the force per unit
// mass the fluid exerts on it; pair terms are antisymmetric (m_i a_ij = -m_j a_ji), so these
// forces sum to minus the force the walls exert on the fluid, and the load on the tank is their
// sum (paper section 2.1). Wall-wall pairs are skipped: walls move rigidly, so their relative
// velocity is normal to x_ij and adds nothing to continuity, and forces within the rigid body
// cancel.
//
// Each particle sums its own neighbours in the order the cell list gives (a gather, no atomics),
// so the result is the same bit for bit whatever the number of OpenMP threads. The sums run over
// the particles packed in cell order (packed_particles.hpp), in cells of side h: five rows of five
// cells around each particle, about half of whose particles lie within the support 2h (a third
// with cells of 2h), each row one contiguous range of the packed arrays. This plain loop, which
// skips the candidates outside the support before the square root and the division, ran faster
// than the vectorised forms tried (every candidate evaluated under a mask, or the neighbours
// gathered into batches first): the whole evaluation took 1.8 ms for 6 700 particles on one core,
// against 2.3 ms reading the particle arrays through the cell list's index in cells of 2h.
#include "cell_list.hpp"
#include "equation_of_state.hpp"
#include "fuel_sph_keys.hpp"
#include "kernel.hpp"
#include "packed_particles.hpp"
#include "pair_list.hpp"
#include "pair_terms.hpp"
#include "particles.hpp"
#include "thread_shares.hpp"
#include "wall_pressure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sloshwing::fuel_sph {

struct SphPhysics {
  WendlandKernel kernel;
  TaitEquation eos;
  double particle_mass = 0;                         // rho0 dx^2 (per unit span) for every particle
  double viscosity = 0;                             // kinematic nu [m^2/s]
  double gravity = 9.80665;                         // along -y of the inertial frame
  double delta = keys::delta_sph.fallback.value();  // density diffusion coefficient (0: off)
  WallModel walls = keys::walls.fallback.value();   // see wall_pressure.hpp
  // > 0: the pairs within the support plus this skin [m] are kept over evaluations and summed once
  // per pair (pair_list.hpp; dynamic walls only); 0: every evaluation gathers each particle's
  // neighbours from a new cell list, below.
  double skin = 0;
};

struct PairCounts {
  std::int64_t fluid_fluid = 0, fluid_wall = 0;
  std::int64_t total() const { return fluid_fluid + fluid_wall; }
};

class SphEquations {
 public:
  explicit SphEquations(SphPhysics physics = {}) : physics_(physics) {}
  const SphPhysics& physics() const { return physics_; }

  // Which right-hand sides to sum: both, or one of them (a scheme that updates densities and
  // velocities at different instants asks for them separately). The others are left as they are.
  enum class Terms { all, momentum, continuity };

  // Rates of every particle of `s` at its positions, velocities and densities, into `out`.
  // `domain` must contain the particles (points outside are still handled, see CellList).
  PairCounts evaluate(const Particles& s, const Box& domain, Rates& out, Terms terms = Terms::all) {
    out.resize(s.size());
    if (physics_.skin > 0) return evaluate_by_pairs(s, domain, out, terms);
    cells_.build(s.x.data(), s.y.data(), s.size(), physics_.kernel.h(), domain, 2);
    const bool momentum = terms != Terms::continuity;
    packed_.pack(s, cells_, physics_.eos, momentum);
    packed_rates_.resize(s.size());
    if (momentum && physics_.walls == WallModel::extrapolated)
      extrapolate_wall_pressures(packed_, s, cells_, physics_.kernel, physics_.eos, physics_.gravity, wall_density_);
    switch (terms) {
      case Terms::all: return sum<true, true>(out);
      case Terms::momentum: return sum<true, false>(out);
      case Terms::continuity: return sum<false, true>(out);
    }
    return {};
  }

  // The extrapolated model's wall densities (by wall number) at the last evaluation with
  // momentum: what a wall particle's density is under that model (for output).
  const std::vector<double>& extrapolated_wall_densities() const { return wall_density_; }

  // The particles were renumbered or replaced: the next evaluation finds its pairs afresh.
  void forget_pairs() { pairs_valid_ = false; }
  // Pair lists built so far (neighbour_skin > 0), for the benchmarks.
  long pair_list_builds() const { return pair_list_builds_; }

 private:
  template <bool momentum, bool continuity>
  PairCounts sum(Rates& out) {
    const double g = physics_.gravity;
    const PairConstants c = pair_constants(continuity);
    const double delta_factor = physics_.delta * physics_.kernel.h() * physics_.eos.reference_sound_speed();
    // Under the extrapolated model a wall's density is not a state: its continuity sum is unused.
    const bool wall_continuity = physics_.walls == WallModel::dynamic;
    const PackedParticles& p = packed_;
    const double *X = p.x.data(), *Y = p.y.data(), *U = p.u.data(), *V = p.v.data(), *RHO = p.rho.data();
    const double *IR = p.inv_rho.data(), *PT = p.pressure_term.data(), *FLUID = p.fluid.data();
    auto particle = [&](std::size_t k) {
      return PairParticle{X[k], Y[k], U[k], V[k], RHO[k], IR[k], momentum ? PT[k] : 0.0, FLUID[k] != 0.0};
    };
    std::int64_t ff = 0, fw = 0;

    // Each thread takes one contiguous range of the packed particles, so that its core's cache
    // holds its own band of cells rather than the whole tank (interleaved chunks made both cores
    // read everything). The ranges carry the work by the running count of candidates, not of
    // particles (particles in cell order run from the floor to the lid, and a dry wall above the
    // surface has far fewer candidates than the fluid), in the shares the threads' measured
    // speeds call for (thread_shares.hpp). Each particle's sum is the same whichever thread
    // computes it, so the split changes no result.
    balance(wall_continuity || momentum);
    ThreadShares& shares = shares_[momentum && continuity ? 0 : momentum ? 1 : 2];
    int max_threads = 1;
#ifdef _OPENMP
    max_threads = omp_get_max_threads();
#endif
    shares.prepare(max_threads);
    seconds_.assign(static_cast<std::size_t>(max_threads), 0.0);  // a thread that records none: nothing learnt
#pragma omp parallel reduction(+ : ff, fw)
    {
      int threads = 1, thread = 0;
#ifdef _OPENMP
      threads = omp_get_num_threads();
      thread = omp_get_thread_num();
      const double started = omp_get_wtime();
#endif
      // Fewer threads than asked for (a nested or limited region): equal ranges, nothing learnt.
      const bool adapted = threads == max_threads;
      const std::size_t k_begin = adapted ? shares.start(thread, work_before_) : range_start(thread, threads);
      const std::size_t k_end = adapted ? shares.start(thread + 1, work_before_) : range_start(thread + 1, threads);
      for (std::size_t k = k_begin; k < k_end; ++k) {
        const bool fluid_i = FLUID[k] != 0.0;
        // A wall particle with no fluid within its cells (a dry wall: most of a part-filled
        // tank's) sums nothing, wall-wall pairs being skipped: its rates are zero. So has one
        // whose only sum, its continuity under the extrapolated model, is unused.
        if (!fluid_i && !active_[k]) {
          if constexpr (momentum) packed_rates_.ax[k] = packed_rates_.ay[k] = 0.0;
          if constexpr (continuity) packed_rates_.drho[k] = 0.0;
          continue;
        }
        const PairParticle i = particle(k);
        PairSums sums;
        cells_.for_each_row(i.x, i.y, [&](std::uint32_t begin, std::uint32_t end) {
          for (std::uint32_t j = begin; j < end; ++j) add_pair<momentum, continuity>(c, i, particle(j), sums);
        });
        if (fluid_i) {
          ff += sums.fluid_pairs;
          fw += sums.wall_pairs;
        }
        if constexpr (momentum) {
          packed_rates_.ax[k] = sums.ax;
          packed_rates_.ay[k] = fluid_i ? sums.ay - g : sums.ay;
        }
        if constexpr (continuity)
          packed_rates_.drho[k] =
              fluid_i ? sums.drho + delta_factor * sums.diffusion : (wall_continuity ? sums.drho : 0.0);
      }
#ifdef _OPENMP
      if (adapted) seconds_[static_cast<std::size_t>(thread)] = omp_get_wtime() - started;
#endif
    }
    shares.record(seconds_);
    unpack<momentum, continuity>(out);
    // Each fluid-fluid pair was seen from both ends.
    return {ff / 2, fw};
  }

  // The constants of every pair term (pair_terms.hpp).
  PairConstants pair_constants(bool continuity) const {
    const TaitEquation& eos = physics_.eos;
    const double h = physics_.kernel.h();
    PairConstants c;
    c.mass = physics_.particle_mass;
    c.viscosity = physics_.viscosity;
    c.regulariser = 0.001 * h * h;
    c.inverse_h = physics_.kernel.inverse_h();
    c.support_squared = physics_.kernel.support_squared();
    c.gradient = physics_.kernel.gradient_constant();
    c.hydrostatic_slope =
        eos.reference_density() * physics_.gravity / (eos.reference_sound_speed() * eos.reference_sound_speed());
    c.diffuse = continuity && physics_.delta > 0;
    return c;
  }

  // The packed rates back into particle order, each thread writing its own contiguous slice of `out`.
  template <bool momentum, bool continuity>
  void unpack(Rates& out) const {
#pragma omp parallel
    unpack_in_team<momentum, continuity>(out);
  }
  // The same as a part of a parallel region the caller has opened, every thread calling it (after
  // a barrier: it reads any particle's packed rates); it ends with a barrier.
  template <bool momentum, bool continuity>
  void unpack_in_team(Rates& out) const {
    const std::size_t n = packed_.size();
    const std::uint32_t* slot = packed_.slot.data();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = slot[i];
      if constexpr (momentum) {
        out.ax[i] = packed_rates_.ax[k];
        out.ay[i] = packed_rates_.ay[k];
      }
      if constexpr (continuity) out.drho[i] = packed_rates_.drho[k];
    }
  }

  // evaluate() with the pairs kept over evaluations (physics_.skin > 0, pair_list.hpp): the list
  // is found again when the particles were renumbered or have moved too far for it; otherwise the
  // particles are packed in the list's order and its pairs summed.
  PairCounts evaluate_by_pairs(const Particles& s, const Box& domain, Rates& out, Terms terms) {
    const bool momentum = terms != Terms::continuity;
    const double reach = physics_.kernel.support() + physics_.skin;
    bool rebuild = !pairs_valid_ || packed_.size() != s.size();
    if (!rebuild) {
      packed_.pack(s, cells_, physics_.eos, momentum);
      rebuild = pair_list_.moved_too_far(packed_, physics_.skin);
    }
    if (rebuild) {
      cells_.build(s.x.data(), s.y.data(), s.size(), 0.5 * reach, domain, 2);
      packed_.pack(s, cells_, physics_.eos, momentum);
      pair_list_.build(packed_, cells_, reach);
      pairs_valid_ = true;
      ++pair_list_builds_;
    }
    packed_rates_.resize(s.size());
    switch (terms) {
      case Terms::all: return sum_pairs<true, true>(out);
      case Terms::momentum: return sum_pairs<true, false>(out);
      case Terms::continuity: return sum_pairs<false, true>(out);
    }
    return {};
  }

  // Each pair's terms once, added to both of its particles at once, the first particles taken in
  // the pair list's colour blocks (pair_list.hpp): the blocks of one colour on all threads, then
  // the next colour, so that no two threads add to one particle and every sum runs in the blocks'
  // order.
  template <bool momentum, bool continuity>
  PairCounts sum_pairs(Rates& out) {
    const std::size_t n = packed_.size();
    const double g = physics_.gravity;
    const PairConstants c = pair_constants(continuity);
    const double delta_factor = physics_.delta * physics_.kernel.h() * physics_.eos.reference_sound_speed();
    const bool wall_continuity = physics_.walls == WallModel::dynamic;
    const PackedParticles& p = packed_;
    const double *X = p.x.data(), *Y = p.y.data(), *U = p.u.data(), *V = p.v.data(), *RHO = p.rho.data();
    const double *IR = p.inv_rho.data(), *PT = p.pressure_term.data(), *FLUID = p.fluid.data();
    // The pairs are read through the list, one partner here and one there: each particle's numbers
    // side by side in one 64-byte record are one cache line a partner, against eight in the packed
    // arrays.
    records_.resize(n);
    for (std::vector<double>* a : {&sum_ax_, &sum_ay_, &sum_drho_, &sum_diffusion_}) a->resize(n);
    const PairParticle* record = records_.data();
    const std::uint32_t *first = pair_list_.first().data(), *partner = pair_list_.partner().data();
    const PairList::Range* ranges = pair_list_.ranges().data();
    double *AX = sum_ax_.data(), *AY = sum_ay_.data(), *DRHO = sum_drho_.data(), *DIFFUSION = sum_diffusion_.data();
    int shares = 1;
#ifdef _OPENMP
    shares = omp_get_max_threads();
#endif
    const std::uint32_t* share_first = pair_list_.share_ranges(shares).data();
    std::int64_t ff = 0, fw = 0;
#pragma omp parallel reduction(+ : ff, fw)
    {
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < n; ++k) {
        records_[k] = PairParticle{X[k], Y[k], U[k], V[k], RHO[k], IR[k], momentum ? PT[k] : 0.0, FLUID[k] != 0.0};
        AX[k] = AY[k] = DRHO[k] = DIFFUSION[k] = 0.0;
      }
      // Particle k's pairs: its own sums at once, its partners' straight into theirs.
      auto sum_particle = [&](std::uint32_t k) {
        const PairParticle i = record[k];
        double ax = 0, ay = 0, drho = 0, diffusion = 0;
        for (std::uint32_t e = first[k]; e < first[k + 1]; ++e) {
          const std::uint32_t j = partner[e];
          PairTerm t;
          if (!pair_term<momentum, continuity>(c, i, record[j], t)) continue;
          if (i.fluid && record[j].fluid)
            ++ff;
          else
            ++fw;
          if constexpr (momentum) {
            ax += t.ax;
            ay += t.ay;
            AX[j] -= t.ax;
            AY[j] -= t.ay;
          }
          if constexpr (continuity) {
            drho += t.drho;
            diffusion += t.diffusion_i;
            DRHO[j] += t.drho;
            DIFFUSION[j] += t.diffusion_j;
          }
        }
        if constexpr (momentum) {
          AX[k] += ax;
          AY[k] += ay;
        }
        if constexpr (continuity) {
          DRHO[k] += drho;
          DIFFUSION[k] += diffusion;
        }
      };
      for (int colour = 0; colour < PairList::kColours; ++colour) {
        const std::uint32_t* colour_share = share_first + colour * (shares + 1);
#pragma omp for schedule(static, 1)
        for (int share = 0; share < shares; ++share)
          for (std::uint32_t r = colour_share[share]; r < colour_share[share + 1]; ++r)
            for (std::uint32_t k = ranges[r].begin; k < ranges[r].end; ++k) sum_particle(k);
      }
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < n; ++k) {
        const bool fluid = FLUID[k] != 0.0;
        if constexpr (momentum) {
          packed_rates_.ax[k] = AX[k];
          packed_rates_.ay[k] = fluid ? AY[k] - g : AY[k];
        }
        if constexpr (continuity)
          packed_rates_.drho[k] = fluid ? DRHO[k] + delta_factor * DIFFUSION[k] : (wall_continuity ? DRHO[k] : 0.0);
      }
      // In the same region: the loop's barrier has the packed rates complete.
      unpack_in_team<momentum, continuity>(out);
    }
    return {ff, fw};
  }

  // The running work estimate over the packed particles: each particle costs its candidates (the
  // particles of its five rows of cells), walls nothing when only their unused continuity sum
  // would be asked for or when no fluid is near them (sum() skips them).
  void balance(bool walls_work) {
    const std::size_t n = packed_.size();
    work_before_.resize(n + 1);
    work_before_[0] = 0;
    const double* X = packed_.x.data();
    const double* Y = packed_.y.data();
    const double* FLUID = packed_.fluid.data();
    active_.resize(n);
    if (walls_work) packed_.count_fluid();  // for fluid_candidates() below
      // The candidates counted on all threads (a serial count would leave the other threads idle for
      // a part of every evaluation), then their running sum, which is cheap.
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      std::uint64_t candidates = 0;
      const bool fluid = FLUID[k] != 0.0;
      active_[k] = fluid || (walls_work && packed_.fluid_candidates(cells_, X[k], Y[k]) > 0);
      if (active_[k])
        cells_.for_each_row(X[k], Y[k], [&](std::uint32_t begin, std::uint32_t end) { candidates += end - begin; });
      work_before_[k + 1] = candidates + 1;
    }
    for (std::size_t k = 0; k < n; ++k) work_before_[k + 1] += work_before_[k];
  }
  // First packed particle of thread t's range: where the running work reaches t / threads of it.
  std::size_t range_start(int t, int threads) const {
    if (t >= threads) return packed_.size();
    const std::uint64_t target =
        work_before_.back() * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(threads);
    return static_cast<std::size_t>(std::lower_bound(work_before_.begin(), work_before_.end(), target) -
                                    work_before_.begin());
  }

  SphPhysics physics_;
  CellList cells_;
  std::vector<std::uint64_t> work_before_;
  std::vector<std::uint8_t> active_;  // per packed particle: has something to sum (see balance)
  // Per kind of sum (both, momentum, continuity: their costs differ), the threads' shares.
  std::array<ThreadShares, 3> shares_;
  std::vector<double> seconds_;
  PackedParticles packed_;
  // The kept pairs (skin > 0) and each particle's sums over them.
  PairList pair_list_;
  bool pairs_valid_ = false;
  long pair_list_builds_ = 0;
  std::vector<double> sum_ax_, sum_ay_, sum_drho_, sum_diffusion_;
  std::vector<PairParticle> records_;
  // The sums are written in packed order and copied back: written straight into particle order,
  // two threads would keep writing into the same cache lines (a particle's neighbours in the
  // packed order are scattered in the particle order), and the line ping-pong between the cores
  // cost more than the second thread gained.
  Rates packed_rates_;
  std::vector<double> wall_density_;
};

}  // namespace sloshwing::fuel_sph
