// Cost of the Euler solver: microseconds per cell per pseudo-time iteration (one 5-stage
// Runge-Kutta step with dissipation and residual smoothing) on the NACA 64A010 O-grid at M = 0.8,
// on 1 and 2 OpenMP threads; the wall time of the steady solution to six orders; and the wall
// time of a coupled flutter run, cases/isogai_flutter.toml (aero_euler + pitch_plunge, M = 0.825,
// V_f = 0.5, 10 periods at 40 steps) on a 128 x 48 grid (6144 cells) on 2 threads, with the
// case's inner convergence (3 orders per step) and with 2 orders, and how far apart their pitch
// histories are (rms difference over the rms of the 3-order run).
//   build/bin/euler_bench            (make bench runs it; --benchmark_filter=none skips the table)
// Targets of the design: at most 0.3 us per cell per pseudo-iteration on one core; the flutter
// run in under a minute on 2 cores.
#include "aero_euler/o_grid.hpp"
#include "aero_euler/section_flow.hpp"

#include <benchmark/benchmark.h>
#include <hdf5.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

// state.range(0): threads. A fixed number of steady pseudo-iterations from the free stream.
void PseudoIteration(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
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
BENCHMARK(PseudoIteration)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// One run of the flutter case through the sloshwing command; returns its wall time and fills
// `alpha` with the pitch history.
static double flutter_run(const std::filesystem::path& out, const std::string& sets, std::vector<double>& alpha) {
  const std::string command = std::string("OMP_NUM_THREADS=2 ") + SLOSHWING_EXECUTABLE + " run " + SLOSHWING_SOURCE_DIR +
                              "/cases/isogai_flutter.toml -q --no-progress --out " + out.string() +
                              " --set simulation.vtk_every=0 --set aerodynamics.cells_around=128"
                              " --set aerodynamics.cells_normal=48 " + sets;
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

static void flutter_runs() {
  const auto dir = std::filesystem::temp_directory_path() / ("euler_bench_" + std::to_string(::getpid()));
  std::vector<double> tight, loose;
  const double t3 = flutter_run(dir / "inner3", "", tight);
  const double t2 = flutter_run(dir / "inner2", "--set aerodynamics.inner_residual_drop=2", loose);
  double diff = 0, norm = 0;
  for (std::size_t i = 0; i < std::min(tight.size(), loose.size()); ++i) {
    diff += (tight[i] - loose[i]) * (tight[i] - loose[i]);
    norm += tight[i] * tight[i];
  }
  std::printf("flutter run, 10 periods, 128 x 48 cells (2 threads): %.1f s with 3 orders per step, %.1f s with 2 "
              "(pitch histories %.2g apart)\n",
              t3, t2, tight.size() == loose.size() && norm > 0 ? std::sqrt(diff / norm) : NAN);
  std::filesystem::remove_all(dir);
}

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  // The steady case to six orders, timed once (as cases/naca64a010_steady.toml runs it).
  omp_set_num_threads(2);
  FlowSettings s;
  s.steady_mode = true;
  s.steady.max_iterations = 6000;
  s.steady.drop_orders = 6;
  const StructuredGrid g = grid(160, 48);
  const auto start = std::chrono::steady_clock::now();
  SectionFlow flow(g, transonic(), s);
  flow.initialize(sloshwing::Motion{});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("steady M = 0.8 on 160 x 48 (2 threads): %d iterations to %.2f orders in %.1f s, cd = %.5f\n",
              flow.report().iterations, std::log10(flow.report().first_residual / flow.report().final_residual),
              seconds, flow.coefficients().cd);
  flutter_runs();
  benchmark::Shutdown();
}
