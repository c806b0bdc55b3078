// Cost of the Euler solver: microseconds per cell per pseudo-time iteration (one 5-stage
// Runge-Kutta step with dissipation and residual smoothing, single grid) on the NACA 64A010 O-grid
// at M = 0.8, on 1 and 2 OpenMP threads; the wall time of the steady solution to six orders on one
// grid and with multigrid (2, 3, 4 grids, V cycles; 3 grids, W cycle); and the wall time of a
// coupled flutter run, cases/isogai_flutter.toml (aero_euler + pitch_plunge, M = 0.825, V_f = 0.5,
// 10 periods at 40 steps) on a 128 x 48 grid (6144 cells) on 2 threads, as the case sets it and
// with one setting changed at a time (retrial start, inner multigrid, inner convergence), and how
// far apart the pitch histories are (rms difference over the rms of the case's).
//   build/bin/euler_bench            (make bench runs it; --benchmark_filter=none skips the table,
//                                     --table-only the timed runs)
// Targets of the design: at most 0.3 us per cell per pseudo-iteration on one core; the flutter
// run in under a minute on 2 cores.
#include "aero_euler/o_grid.hpp"
#include "aero_euler/section_flow.hpp"
#include "pinned_cpu.hpp"

#include <benchmark/benchmark.h>
#include <hdf5.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::aero_euler;

StructuredGrid grid(int around, int normal) {
  GridParameters p;
  p.cells_around = around;
  p.cells_normal = normal;
  return generate_o_grid(p, SymmetricAerofoil::naca64a010());
}

ReferenceFlow transonic() {
  ReferenceFlow f;
  f.mach = 0.8;
  f.semichord = 0.5;
  f.sound_speed = 340.3;
  f.elastic_axis = -0.5;
  return f;
}

// A fixed number of steady single-grid pseudo-iterations from the free stream, on the threads set.
void time_pseudo_iterations(benchmark::State& state) {
  const StructuredGrid g = grid(160, 48);
  FlowSettings s;
  s.steady_mode = true;
  s.steady.max_iterations = 100;
  s.steady.drop_orders = 30;  // never reached: always 100 iterations
  s.steady.floor = 0;
  double cells = 0, iterations = 0, seconds = 0;
  for (auto _ : state) {
    SectionFlow flow(g, transonic(), s);
    const auto start = std::chrono::steady_clock::now();
    flow.initialize(sloshwing::Motion{});  // the steady iterations
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cells = double(flow.metrics().cell_count());
    iterations += flow.report().iterations;
  }
  state.counters["us_per_cell_iteration"] = 1e6 * seconds / (cells * iterations);
  state.counters["cells"] = cells;
}

// state.range(0): threads, wherever the system runs them.
void PseudoIteration(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
  time_pseudo_iterations(state);
}
BENCHMARK(PseudoIteration)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// state.range(0): the CPU one thread is pinned to (pinned_cpu.hpp).
void PseudoIterationOnCpu(benchmark::State& state) {
  sloshwing::bench::on_cpu(state, int(state.range(0)), [&] { time_pseudo_iterations(state); });
}
BENCHMARK(PseudoIterationOnCpu)->Apply(sloshwing::bench::each_cpu)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// One run of the flutter case through the sloshwing command; returns its wall time and fills
// `alpha` with the pitch history.
static double flutter_run(const std::filesystem::path& out, const std::string& sets, std::vector<double>& alpha) {
  const std::string command = std::string("OMP_NUM_THREADS=2 ") + SLOSHWING_EXECUTABLE + " run " +
                              SLOSHWING_SOURCE_DIR + "/cases/isogai_flutter.toml -q --no-progress --out " +
                              out.string() +
                              " --set simulation.vtk_every=0 --set aerodynamics.cells_around=128"
                              " --set aerodynamics.cells_normal=48 " +
                              sets;
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  alpha.clear();
  if (status != 0) return NAN;
  const hid_t file = H5Fopen((out / "history.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, "/history/scalars/structure/alpha", H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  alpha.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, alpha.data());
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(file);
  return seconds;
}

static double rms_apart(const std::vector<double>& a, const std::vector<double>& reference) {
  if (a.size() != reference.size() || a.empty()) return NAN;
  double diff = 0, norm = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff += (a[i] - reference[i]) * (a[i] - reference[i]);
    norm += reference[i] * reference[i];
  }
  return norm > 0 ? std::sqrt(diff / norm) : NAN;
}

static void flutter_runs() {
  const auto dir = std::filesystem::temp_directory_path() / ("euler_bench_" + std::to_string(::getpid()));
  struct Variant {
    const char* name;
    const char* sets;
  };
  const Variant variants[] = {
      {"the case (3 orders per step, retrials from the last trial, single-grid inner iterations)", ""},
      {"retrials from the committed flow", "--set aerodynamics.retrial_start='\"committed\"'"},
      {"inner iterations on 2 multigrid levels", "--set aerodynamics.inner_multigrid_levels=2"},
      {"inner iterations on 3 multigrid levels", "--set aerodynamics.inner_multigrid_levels=3"},
      {"2 orders per step", "--set aerodynamics.inner_residual_drop=2"},
  };
  std::printf("flutter run, 10 periods, 128 x 48 cells, 2 threads (pitch history rms apart from the case's):\n");
  std::vector<double> reference;
  for (const Variant& v : variants) {
    std::vector<double> alpha;
    const double seconds = flutter_run(dir / "run", v.sets, alpha);
    if (reference.empty()) reference = alpha;
    std::printf("  %-88s %6.1f s  %.2g\n", v.name, seconds, rms_apart(alpha, reference));
    std::filesystem::remove_all(dir / "run");
  }
  std::filesystem::remove_all(dir);
}

// The steady case to six orders on one grid and with multigrid, timed once each.
static void steady_runs() {
  omp_set_num_threads(2);
  const StructuredGrid g = grid(160, 48);
  std::printf("steady M = 0.8 on 160 x 48 to six orders, 2 threads:\n");
  double single = 0;
  struct Variant {
    int levels, gamma;
    double coarse_eps2;
  };
  // W cycles visit the coarse grids twice per cycle and need the lighter coarse dissipation.
  for (const Variant& v :
       {Variant{1, 1, 0.5}, Variant{2, 1, 0.5}, Variant{3, 1, 0.5}, Variant{4, 1, 0.5}, Variant{3, 2, 0.25}}) {
    FlowSettings s;
    s.steady_mode = true;
    s.steady.max_iterations = 6000;
    s.steady.drop_orders = 6;
    s.multigrid.levels = v.levels;
    s.multigrid.gamma = v.gamma;
    s.multigrid.coarse_eps2 = v.coarse_eps2;
    const auto start = std::chrono::steady_clock::now();
    SectionFlow flow(g, transonic(), s);
    try {
      flow.initialize(sloshwing::Motion{});
    } catch (const std::exception& e) {
      std::printf("  %d grids: %s\n", v.levels, e.what());
      continue;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (v.levels == 1) single = seconds;
    std::printf("  %d grid%s%-9s %5d %s to %.2f orders in %5.2f s (%.2fx the single grid's speed), cd = %.6f\n",
                v.levels, v.levels == 1 ? "" : "s", v.levels == 1 ? "" : (v.gamma == 1 ? ", V cycle" : ", W cycle"),
                flow.report().iterations, v.levels == 1 ? "steps " : "cycles",
                std::log10(flow.report().first_residual / flow.report().final_residual), seconds, single / seconds,
                flow.coefficients().cd);
  }
}

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each figure as soon as it is measured
  // --table-only: Google Benchmark's table alone, without the timed steady and flutter runs.
  bool table_only = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--table-only") {
      table_only = true;
      for (int k = i; k + 1 < argc; ++k) argv[k] = argv[k + 1];
      --argc;
      break;
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  if (!table_only) {
    steady_runs();
    flutter_runs();
  }
  benchmark::Shutdown();
}
