// The pairs kept over evaluations ([fuel.fuel_sph] neighbour_skin > 0, fuel_sph/pair_list.hpp)
// give the right-hand sides of the gather that searches anew every evaluation, to round-off (they
// add the same terms in another order); the same bit for bit on 1 and 2 threads; found again when
// the particles have moved by half the skin relative to each other, and not for a translation of
// the whole tank. The blocks of one colour add to disjoint sets of particles.
#include "fuel_sph/sph_equations.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using namespace sloshwing::fuel_sph;

constexpr double kDx = 0.02, kRho0 = 800, kC0 = 20, kG = 9.81;

SphPhysics physics(double skin_in_h) {
  SphPhysics p;
  p.kernel = WendlandKernel(2.0 * kDx);
  p.eos = TaitEquation(kRho0, kC0);
  p.particle_mass = kRho0 * kDx * kDx;
  p.viscosity = 1e-4;
  p.gravity = kG;
  p.delta = 0.1;  // density diffusion on: its pair term is not antisymmetric
  p.skin = skin_in_h * p.kernel.h();
  return p;
}

// A jittered block of fluid, 30 x 12 particles, with random velocities and densities, on a floor
// and between two walls of three layers of wall particles.
Particles block(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2 * kDx, 0.2 * kDx), speed(-0.5, 0.5), density(0.99, 1.02);
  Particles s;
  std::vector<double> x, y, u, v, rho;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 12; ++j) {
      x.push_back((i + 0.5) * kDx + jitter(rng));
      y.push_back((j + 0.5) * kDx + jitter(rng));
      u.push_back(speed(rng));
      v.push_back(speed(rng));
      rho.push_back(kRho0 * density(rng));
    }
  s.fluid_count = x.size();
  for (int layer = 1; layer <= 3; ++layer) {
    for (int i = -3; i < 33; ++i) {  // the floor
      x.push_back((i + 0.5) * kDx);
      y.push_back((0.5 - layer) * kDx);
    }
    for (int j = 0; j < 20; ++j)
      for (double wall_x : {(0.5 - layer) * kDx, (29.5 + layer) * kDx}) {
        x.push_back(wall_x);
        y.push_back((j + 0.5) * kDx);
      }
  }
  s.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    s.x[k] = x[k];
    s.y[k] = y[k];
    s.vx[k] = k < u.size() ? u[k] : 0.0;
    s.vy[k] = k < v.size() ? v[k] : 0.0;
    s.rho[k] = k < rho.size() ? rho[k] : kRho0 * density(rng);
    s.id[k] = static_cast<std::int32_t>(k);
  }
  return s;
}

const Box kDomain{-0.2, -0.2, 0.8, 0.6};

void expect_rates_near(const Rates& a, const Rates& b) {
  ASSERT_EQ(a.ax.size(), b.ax.size());
  double scale_a = 0, scale_r = 0;
  for (std::size_t k = 0; k < a.ax.size(); ++k) {
    scale_a = std::max({scale_a, std::abs(a.ax[k]), std::abs(a.ay[k])});
    scale_r = std::max(scale_r, std::abs(a.drho[k]));
  }
  for (std::size_t k = 0; k < a.ax.size(); ++k) {
    EXPECT_NEAR(a.ax[k], b.ax[k], 1e-12 * scale_a) << "particle " << k;
    EXPECT_NEAR(a.ay[k], b.ay[k], 1e-12 * scale_a) << "particle " << k;
    EXPECT_NEAR(a.drho[k], b.drho[k], 1e-12 * scale_r) << "particle " << k;
  }
}

Rates gathered(const Particles& s) {
  SphEquations gather(physics(0));
  Rates r;
  gather.evaluate(s, kDomain, r);
  return r;
}

TEST(SphPairList, KeptPairsGiveTheGathersRatesToRoundOff) {
  const Particles s = block(1);
  SphEquations kept(physics(0.1));
  Rates r;
  const PairCounts counts = kept.evaluate(s, kDomain, r);
  expect_rates_near(gathered(s), r);
  SphEquations gather(physics(0));
  Rates g;
  const PairCounts expected = gather.evaluate(s, kDomain, g);
  EXPECT_EQ(counts.fluid_fluid, expected.fluid_fluid);
  EXPECT_EQ(counts.fluid_wall, expected.fluid_wall);
  EXPECT_GT(counts.fluid_wall, 0);
}

TEST(SphPairList, RatesAreTheSameBitForBitOnOneAndTwoThreads) {
  const Particles s = block(2);
  Rates one, two;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  SphEquations a(physics(0.1));
  a.evaluate(s, kDomain, one);
  omp_set_num_threads(2);
  SphEquations b(physics(0.1));
  b.evaluate(s, kDomain, two);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.ax, two.ax);
  EXPECT_EQ(one.ay, two.ay);
  EXPECT_EQ(one.drho, two.drho);
}

TEST(SphPairList, PairsAreFoundAgainOnlyWhenParticlesMoveApartByHalfTheSkin) {
  Particles s = block(3);
  SphEquations kept(physics(0.1));
  Rates r;
  kept.evaluate(s, kDomain, r);
  ASSERT_EQ(kept.pair_list_builds(), 1);
  // The whole tank moved 5 cm: no pair changed, the list stands.
  for (std::size_t k = 0; k < s.size(); ++k) s.x[k] += 0.05;
  kept.evaluate(s, kDomain, r);
  EXPECT_EQ(kept.pair_list_builds(), 1);
  expect_rates_near(gathered(s), r);
  // The fluid moved by a fifth of the skin relative to the walls: still within the list's reach.
  const double h = 2 * kDx;
  for (std::size_t k = 0; k < s.fluid_count; ++k) s.y[k] += 0.02 * h;
  kept.evaluate(s, kDomain, r);
  EXPECT_EQ(kept.pair_list_builds(), 1);
  expect_rates_near(gathered(s), r);
  // Every other fluid particle moved by 0.3 h: new pairs, a new list, the gather's rates again.
  for (std::size_t k = 0; k < s.fluid_count; k += 2) s.x[k] += 0.3 * h;
  kept.evaluate(s, kDomain, r);
  EXPECT_EQ(kept.pair_list_builds(), 2);
  expect_rates_near(gathered(s), r);
  // Renumbered particles: found afresh when told.
  kept.forget_pairs();
  kept.evaluate(s, kDomain, r);
  EXPECT_EQ(kept.pair_list_builds(), 3);
}

TEST(SphPairList, BlocksOfOneColourAddToDisjointParticles) {
  // What lets the threads add each pair to both of its particles at once: within a colour, no
  // particle is a first particle or a partner in two blocks.
  const Particles s = block(4);
  const SphPhysics ph = physics(0.1);
  const double reach = ph.kernel.support() + ph.skin;
  CellList cells;
  cells.build(s.x.data(), s.y.data(), s.size(), 0.5 * reach, kDomain, 2);
  PackedParticles packed;
  packed.pack(s, cells, ph.eos, true);
  PairList list;
  list.build(packed, cells, reach);
  const auto& block_first = list.block_first();
  ASSERT_EQ(block_first.size(), std::size_t(PairList::kColours + 1));
  std::size_t pairs_seen = 0, particles_seen = 0;
  for (int colour = 0; colour < PairList::kColours; ++colour) {
    std::vector<int> owner(packed.size(), -1);
    EXPECT_GT(block_first[colour + 1], block_first[colour]) << "colour " << colour << " has no blocks";
    for (std::uint32_t b = block_first[colour]; b < block_first[colour + 1]; ++b)
      for (std::uint32_t r = list.range_first()[b]; r < list.range_first()[b + 1]; ++r)
        for (std::uint32_t k = list.ranges()[r].begin; k < list.ranges()[r].end; ++k) {
          ++particles_seen;
          std::vector<std::uint32_t> touched{k};
          for (std::uint32_t e = list.first()[k]; e < list.first()[k + 1]; ++e) touched.push_back(list.partner()[e]);
          pairs_seen += touched.size() - 1;
          for (std::uint32_t j : touched) {
            EXPECT_TRUE(owner[j] == -1 || owner[j] == int(b))
                << "particle " << j << " in blocks " << owner[j] << " and " << b;
            owner[j] = int(b);
          }
        }
  }
  // Every particle is a first particle once, and every pair is summed once.
  EXPECT_EQ(particles_seen, packed.size());
  EXPECT_EQ(pairs_seen, list.pairs());
}

}  // namespace
