// Figures of the fuel_sph solver on one scene, the standing-wave tank of cases/standing_wave.toml
// (1 m wide, 0.5 m deep, first-mode tilt 2 cm) at dx = 1 cm: 5 000 fluid and 1 600 wall particles.
//
//   sph_bench [--benchmark_min_time=...]
//
// prints, after Google Benchmark's own table:
//   pair terms per second per core: the (i, j) terms of the momentum and continuity sums one
//     thread evaluates per second (each fluid-fluid and fluid-wall pair is summed from both of its
//     ends, the price of a gather that needs no atomics), and the distinct pairs per second;
//   the speed-up of a whole symplectic coupled step (ten substeps) on 2 OpenMP threads over 1;
//   the cost of the Newmark scheme against the symplectic one on the same scene at the same
//     substeps (so the ratio of time per simulated second);
//   the heap bytes per particle of a solver that has stepped with each scheme.
// Wall-clock times, the fastest of ten repetitions, which run in random order (Google Benchmark's
// random interleaving, on unless --benchmark_enable_random_interleaving=false): on a shared host
// the speed of the memory system changes over seconds, and interleaving lets the 1- and 2-thread
// runs see the same conditions instead of one of them catching a slow spell.
#include "fuel_sph/sph_solver.hpp"
#include "pinned_cpu.hpp"

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace sloshwing;
using namespace sloshwing::fuel_sph;

constexpr double g = 9.80665;

// The kept pairs' skin of the benchmarks that keep them ([fuel.fuel_sph] neighbour_skin, in h).
constexpr double kSkin = 0.1;

std::unique_ptr<SphSolver> standing_wave(Scheme scheme, double dx = 0.01, bool kept_pairs = false) {
  SolverSettings s = make_settings(dx, 2.0, 800.0, 10 * std::sqrt(2 * g * 1.0), 1e-6, g);
  s.scheme = scheme;
  if (kept_pairs) s.physics.skin = kSkin * s.physics.kernel.h();
  FillSpec fill;
  fill.level = 0.0;  // 0.5 m deep in a tank 1 m high centred on the reference point
  fill.wave_amplitude = 0.02;
  auto solver = std::make_unique<SphSolver>(s, TankGeometry::rectangle(1.0, 1.0, {0.0, 0.0}), fill);
  solver->initialize(Motion{});
  return solver;
}

// One coupled step of ten substeps, each at 0.9 of the stable step of the initial state, the same
// for both schemes (the plugin subcycles like this inside every coupled step).
constexpr int substeps = 10;
Step coupled_step(const SphSolver& solver, double t) {
  Step step;
  step.t = t;
  step.substeps = substeps;
  step.dt = substeps * 0.9 * solver.stable_dt();
  return step;
}

// Both right-hand sides at one state of the standing wave at spacing dx, on the threads set; with
// kept_pairs, by the pairs kept over evaluations (pair_list.hpp), found in the untimed first one.
void BM_Rates_body(benchmark::State& state, double dx = 0.01, bool kept_pairs = false) {
  auto solver = standing_wave(Scheme::symplectic, dx, kept_pairs);
  SphEquations equations(solver->settings().physics);
  const Particles particles = solver->committed();
  const Box domain = solver->tank().bounding_box().expanded(0.2);
  Rates rates;
  // Once untimed: a million particles take a single timed evaluation, which would otherwise
  // include the first touch of every buffer the equations keep.
  PairCounts pairs = equations.evaluate(particles, domain, rates);
  for (auto _ : state) {
    pairs = equations.evaluate(particles, domain, rates);
    benchmark::DoNotOptimize(rates.ax.data());
  }
  const double evaluations = static_cast<double>(state.iterations());
  state.counters["particles"] = static_cast<double>(particles.size());
  state.counters["pairs"] = static_cast<double>(pairs.total());
  state.counters["terms_per_s"] =
      benchmark::Counter(2.0 * static_cast<double>(pairs.total()) * evaluations, benchmark::Counter::kIsRate);
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(pairs.total()) * evaluations, benchmark::Counter::kIsRate);
}

// state.range(0): threads, wherever the system runs them; range(1): 1 to keep the pairs.
void BM_Rates(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  BM_Rates_body(state, 0.01, state.range(1) != 0);
}
BENCHMARK(BM_Rates)
    ->ArgNames({"threads", "kept_pairs"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->UseRealTime()
    ->Repetitions(10)
    ->Unit(benchmark::kMillisecond);

// The right-hand sides on one thread pinned to CPU state.range(0) (pinned_cpu.hpp): two threads
// can at best add the two CPUs' speeds, which these runs measure one by one.
void BM_RatesOnCpu(benchmark::State& state) {
  state.counters["threads"] = 1;
  sloshwing::bench::on_cpu(state, static_cast<int>(state.range(0)), [&] { BM_Rates_body(state); });
}
BENCHMARK(BM_RatesOnCpu)
    ->Apply(sloshwing::bench::each_cpu)
    ->UseRealTime()
    ->Repetitions(10)
    ->Unit(benchmark::kMillisecond);

// Both right-hand sides on one thread for about 1e4, 1e5 and 1e6 particles (dx = 7, 2.2 and
// 0.7 mm): the cost per particle should not grow with their number (cell lists are O(n); what
// can grow is the cache misses once the particles no longer fit in the caches).
constexpr double scaling_dx[] = {0.007, 0.0022, 0.0007};
void BM_RatesScaling(benchmark::State& state) {
  omp_set_num_threads(1);
  BM_Rates_body(state, scaling_dx[state.range(0)]);
}
BENCHMARK(BM_RatesScaling)->DenseRange(0, 2)->UseRealTime()->Repetitions(3)->Unit(benchmark::kMillisecond);

// A coupled step (fluid renumbered, then per substep walls placed, integrated, checked), advanced
// and committed.
void BM_Substep(benchmark::State& state) {
  const Scheme scheme = state.range(0) == 0 ? Scheme::symplectic : Scheme::newmark;
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto solver = standing_wave(scheme, 0.01, state.range(2) != 0);
  double t = 0;
  for (auto _ : state) {
    const Step step = coupled_step(*solver, t);
    solver->advance(step);
    solver->commit();
    t += step.dt;
  }
  state.counters["particles"] = static_cast<double>(solver->fluid_count() + solver->wall_count());
  state.counters["newmark_passes"] = solver->committed_summary().most_iterations;
}
BENCHMARK(BM_Substep)
    ->ArgNames({"newmark", "threads", "kept_pairs"})
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({0, 1, 1})
    ->Args({0, 2, 1})
    ->UseRealTime()
    ->Repetitions(10)
    ->Unit(benchmark::kMillisecond);

// Keeps the fastest of each benchmark's repetitions (its real time per iteration and counters)
// for the summary: other work on the machine only ever slows a repetition down.
class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      std::string name = r.benchmark_name();
      const auto repeats = name.find("/repeats:");
      if (repeats != std::string::npos) name.erase(repeats, name.find('/', repeats + 1) - repeats);
      const double t = r.GetAdjustedRealTime();
      if (time.count(name) && time[name] <= t) continue;
      time[name] = t;
      for (const auto& [counter_name, counter] : r.counters) counters[name][counter_name] = counter.value;
    }
  }
  std::map<std::string, double> time;
  std::map<std::string, std::map<std::string, double>> counters;
};

// Heap bytes held by a solver of this scene after it has stepped (so with the integrator's own
// buffers), per particle.
double bytes_per_particle(Scheme scheme) {
  const std::size_t before = mallinfo2().uordblks;
  auto solver = standing_wave(scheme);
  double t = 0;
  for (int k = 0; k < 2; ++k) {
    const Step step = coupled_step(*solver, t);
    solver->advance(step);
    solver->commit();
    t += step.dt;
  }
  const std::size_t after = mallinfo2().uordblks;
  return static_cast<double>(after - before) / static_cast<double>(solver->fluid_count() + solver->wall_count());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  bool chosen = false;
  for (char* a : args) chosen = chosen || std::string(a).rfind("--benchmark_enable_random_interleaving", 0) == 0;
  if (!chosen) args.insert(args.begin() + 1, interleave.data());
  argc = static_cast<int>(args.size());
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();

  auto time = [&](const std::string& name) {
    const auto it = collector.time.find(name);
    return it == collector.time.end() ? NAN : it->second;
  };
  auto counter = [&](const std::string& name, const std::string& c) {
    const auto it = collector.counters.find(name);
    return it == collector.counters.end() ? NAN : it->second[c];
  };
  const std::string rates1 = "BM_Rates/threads:1/kept_pairs:0/real_time",
                    rates2 = "BM_Rates/threads:2/kept_pairs:0/real_time";
  const std::string kept1 = "BM_Rates/threads:1/kept_pairs:1/real_time",
                    kept2 = "BM_Rates/threads:2/kept_pairs:1/real_time";
  const std::string symp1 = "BM_Substep/newmark:0/threads:1/kept_pairs:0/real_time";
  const std::string symp2 = "BM_Substep/newmark:0/threads:2/kept_pairs:0/real_time";
  const std::string symk1 = "BM_Substep/newmark:0/threads:1/kept_pairs:1/real_time";
  const std::string symk2 = "BM_Substep/newmark:0/threads:2/kept_pairs:1/real_time";
  const std::string newm1 = "BM_Substep/newmark:1/threads:1/kept_pairs:0/real_time";
  std::printf("\nfuel_sph, standing-wave tank at dx = 1 cm (%.0f particles):\n", counter(symp1, "particles"));
  std::printf("  pair terms per second per core   %.3g  (%.3g distinct pairs per second)\n",
              counter(rates1, "terms_per_s"), counter(rates1, "pairs_per_s"));
  std::printf("  2-thread speed-up                %.2f (coupled step), %.2f (right-hand sides)\n",
              time(symp1) / time(symp2), time(rates1) / time(rates2));
  std::printf(
      "  with kept pairs (neighbour_skin %.2g): %.3g distinct pairs per second per core (%.2fx the gather's); "
      "coupled step %.2fx the gather's on 1 thread, 2-thread speed-up %.2f (coupled step), %.2f (right-hand "
      "sides)\n",
      kSkin, counter(kept1, "pairs_per_s"), time(rates1) / time(kept1), time(symp1) / time(symk1),
      time(symk1) / time(symk2), time(kept1) / time(kept2));
  // Two threads at best add the speeds of the two CPUs: the efficiency is their 2-thread speed over
  // that sum, whatever the CPUs' difference.
  const double cpu0 = time("BM_RatesOnCpu/0/real_time"), cpu1 = time("BM_RatesOnCpu/1/real_time");
  std::printf(
      "  right-hand sides on one thread   %.2f ms on CPU 0, %.2f ms on CPU 1 (%.3g and %.3g distinct pairs per "
      "second); 2 threads %.2f ms, %.0f %% of the two CPUs' summed speed\n",
      cpu0, cpu1, counter("BM_RatesOnCpu/0/real_time", "pairs_per_s"),
      counter("BM_RatesOnCpu/1/real_time", "pairs_per_s"), time(rates2),
      100 * (1 / time(rates2)) / (1 / cpu0 + 1 / cpu1));
  std::printf("  Newmark / symplectic cost        %.2f per simulated second (%.0f fixed-point passes)\n",
              time(newm1) / time(symp1), counter(newm1, "newmark_passes"));
  std::printf("  cost against particle count (right-hand sides, one thread):\n");
  double first_per_particle = NAN;
  for (int k = 0; k < 3; ++k) {
    const std::string name = "BM_RatesScaling/" + std::to_string(k) + "/real_time";
    const double n = counter(name, "particles"), per_particle = time(name) * 1e6 / n;  // ns
    if (k == 0) first_per_particle = per_particle;
    std::printf(
        "    %9.0f particles  %9.2f ms  %6.1f ns per particle (%.2f of the smallest)  %.3g distinct pairs per second\n",
        n, time(name), per_particle, per_particle / first_per_particle, counter(name, "pairs_per_s"));
  }
  std::printf("  heap bytes per particle          %.0f (symplectic), %.0f (Newmark)\n",
              bytes_per_particle(Scheme::symplectic), bytes_per_particle(Scheme::newmark));
  return 0;
}
