// Aerodynamics plugin "aero_euler": the compressible Euler equations around a NACA 64A010 section on
// a body-fitted O-grid that moves rigidly with the section. Cell-centred finite volumes with the JST
// scheme, BDF2 dual time stepping with a five-stage Runge-Kutta scheme in pseudo time (local time
// steps, implicit residual smoothing), slip wall and characteristic far field. The flow comes from
// [reference]: semichord, density, speed (or mach) and sound_speed, elastic_axis.
//
// Keys (all optional):
//   cells_around = 160, cells_normal = 48        grid size (cells around the aerofoil, outward)
//   far_field_radius_chords = 25                 distance of the far field
//   wall_spacing_chords = 0.002                  first cell height
//   max_stretching = 1.25                        refuse grids that would need more growth than this
//   mode = "unsteady" | "steady"                 steady: each step is the steady flow at its pose
//   initial = "free_stream" | "steady"           flow at t = 0 (unsteady mode)
//   cfl = 6                                      pseudo-time CFL number
//   smoothing = cfl / 3                          implicit residual smoothing strength (<= 1: off)
//   kappa2 = 0.5, kappa4 = 1/64                  JST dissipation coefficients
//   inner_iterations = 100, inner_residual_drop = 3     per real step (orders of magnitude below
//                                                the residual of the committed flow U^n)
//   on_unconverged = "warn" | "error"            a step whose inner iterations stop at their cap:
//                                                warn (the scalar inner_converged is 0) or stop (exit 3)
//   inner_start = "extrapolated" | "previous"    where the inner iterations start: U^n + w (U^n - U^{n-1})
//                                                (fewer iterations to the same target) or U^n
//   retrial_start = "last_trial" | "committed"   where the next coupling iteration of the same step
//                                                starts: the flow the last one reached, or as the first
//   steady_iterations = 6000, steady_residual_drop = 6  steady solutions
//   multigrid_levels = 3                         grids of the FAS multigrid for steady solutions
//                                                (1: single grid); by default the most up to 3 that
//                                                the cell counts allow (they halve levels - 1 times)
//   inner_multigrid_levels = 1                   the same for the dual-time inner iterations
//   multigrid_cycle = "V" | "W"                  coarse-grid visits per cycle: 1 or 2
//   multigrid_coarse_eps2 = 0.5                  coarse grids' second-difference dissipation
//                                                (negative: the fine grid's JST)
// `initial` is ignored in steady mode, which always starts from the steady flow. A step is taken
// whole (the aerodynamics is not subcycled), with the grid at the pose of its end.
#include <sloshwing/toolkit/aerofoil.hpp>
#include <sloshwing/toolkit/memory_limit.hpp>
#include "entropy_error.hpp"
#include "flow_output.hpp"
#include "grid_transfer.hpp"
#include "grid_cache.hpp"
#include "section_flow.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

namespace sloshwing::aero_euler {
namespace {

ConvergenceControl read_convergence(const Params& p, const char* iterations_key, int iterations, const char* drop_key,
                                    double drop) {
  ConvergenceControl c;
  c.max_iterations = static_cast<int>(p.get_integer_or(iterations_key, iterations, 1, 10'000'000));
  c.drop_orders = p.get_number(drop_key, drop, Bounds::open(0, 15));
  return c;
}

// A number of multigrid grids: as given (checked against the grid), or by default the most up to
// `preferred` that the grid allows.
int read_grid_levels(const Params& p, const char* key, const GridParameters& g, int preferred) {
  if (!p.has(key)) {
    int levels = preferred;
    while (levels > 1 && !halves_to(g.cells_around, g.cells_normal, levels)) --levels;
    return levels;
  }
  const int levels = static_cast<int>(p.get_integer_or(key, preferred, 1, 6));
  if (!halves_to(g.cells_around, g.cells_normal, levels))
    throw p.error(key, halving_rule(g.cells_around, g.cells_normal, levels));
  return levels;
}

class AeroEuler final : public Aerodynamics {
 public:
  void configure(const Params& p, const Context& ctx) override {
    const std::string who = "aerodynamics plugin 'aero_euler'";
    log_ = ctx.log;
    const ReferenceScales& r = ctx.reference;
    ReferenceFlow f;
    f.semichord = r.require(r.semichord, "semichord", who);
    f.density = r.require(r.density, "density", who);
    f.sound_speed = r.require(r.sound_speed, "sound_speed", who);
    f.elastic_axis = r.require(r.elastic_axis, "elastic_axis", who);
    const double speed = r.require(r.speed, "speed", who);
    if (!(speed > 0)) throw InputError(who + " needs a free-stream [reference] speed (or mach) > 0");
    f.mach = speed / f.sound_speed;

    GridParameters g;
    g.cells_around = static_cast<int>(p.get_integer_or("cells_around", g.cells_around, 16, 100000));
    g.cells_normal = static_cast<int>(p.get_integer_or("cells_normal", g.cells_normal, 4, 100000));
    if (g.cells_around % 2 != 0) throw p.error("cells_around", "must be even (the leading edge is a grid node)");
    // About 1 KiB a cell with the coarser multigrid levels and the dual-time history (measured:
    // 0.82 KiB between 128 x 40 and 512 x 160), counted before anything is allocated.
    const double cells = double(g.cells_around) * double(g.cells_normal);
    if (const double bytes = 1024.0 * cells, limit = toolkit::memory_limit_bytes(); bytes > limit)
      throw p.error("cells_normal", std::to_string(g.cells_around) + " x " + std::to_string(g.cells_normal) +
                                        " cells would take about " + toolkit::gigabytes(bytes) + ", more than the memory "
                                        "limit of " + toolkit::gigabytes(limit) + " (--memory-limit raises it)");
    cells_ = cells;
    g.far_field_radius = p.get_number("far_field_radius_chords", g.far_field_radius, Bounds::closed(5, 200));
    g.wall_spacing = p.get_number("wall_spacing_chords", g.wall_spacing, Bounds::open(0, 0.05));
    g.max_stretching = p.get_number("max_stretching", g.max_stretching, Bounds::open(1, 2));

    FlowSettings s;
    s.steady_mode = p.get_choice_or("mode", {"unsteady", "steady"}, "unsteady") == "steady";
    s.steady_start = p.get_choice_or("initial", {"free_stream", "steady"}, "free_stream") == "steady";
    s.pseudo_time.cfl = p.get_number("cfl", s.pseudo_time.cfl, Bounds::open(0, 20));
    // The residual smoothing's strength is the CFL number over the largest the five-stage scheme
    // takes unsmoothed (about 3); it sets the local coefficients (residual_smoothing.hpp).
    s.pseudo_time.smoothing.cfl_ratio =
        p.get_number("smoothing", s.pseudo_time.cfl / 3.0, Bounds::closed(0, 10));
    s.dissipation.kappa2 = p.get_number("kappa2", s.dissipation.kappa2, Bounds::closed(0, 2));
    s.dissipation.kappa4 = p.get_number("kappa4", s.dissipation.kappa4, Bounds::closed(0, 0.1));
    s.inner = read_convergence(p, "inner_iterations", 100, "inner_residual_drop", 3);
    // A step whose inner iterations stop at their cap passes its loads on ("warn", counted in the
    // scalar inner_converged) or stops the run ("error", exit 3).
    stop_on_unconverged_ = p.get_choice_or("on_unconverged", {"warn", "error"}, "warn") == "error";
    s.extrapolated_start = p.get_choice_or("inner_start", {"extrapolated", "previous"}, "extrapolated") == "extrapolated";
    s.warm_retrials = p.get_choice_or("retrial_start", {"last_trial", "committed"}, "last_trial") == "last_trial";
    s.steady = read_convergence(p, "steady_iterations", 6000, "steady_residual_drop", 6);
    s.multigrid.levels = read_grid_levels(p, "multigrid_levels", g, 3);
    s.inner_grids = read_grid_levels(p, "inner_multigrid_levels", g, 1);
    s.multigrid.gamma = p.get_choice_or("multigrid_cycle", {"V", "W"}, "V") == "W" ? 2 : 1;
    s.multigrid.coarse_eps2 = p.get_number("multigrid_coarse_eps2", s.multigrid.coarse_eps2, Bounds::closed(-1, 1));

    GridSource source;
    try {
      source = load_or_generate_grid(g, SymmetricAerofoil::naca64a010(), ctx.cache_dir);
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      const std::string key = message.substr(0, message.find(':'));
      throw p.error(p.has(key) ? key : "cells_normal", message.substr(message.find(':') + 2));
    }
    const GridQuality q = grid_quality(source.grid, g);
    std::ostringstream m;
    m << "O-grid " << g.cells_around << " x " << g.cells_normal << " ("
      << (source.from_cache ? "read from " : "generated; cached in ") << source.file.string() << "), stretching "
      << q.stretching << ", smallest cell " << q.min_cell_area << " c^2, wall skew " << q.max_wall_skew_deg_ahead_of_te
      << " deg (" << q.max_wall_skew_deg << " at the trailing edge); M = " << f.mach
      << (s.steady_mode ? ", steady" : ", unsteady (BDF2 dual time)") << "; multigrid " << s.multigrid.levels
      << " grids for steady solutions, " << s.inner_grids << " for inner iterations";
    log_->info(m.str());
    if (!source.problem.empty()) log_->warn("the grid could not be cached: " + source.problem);
    if (!(q.min_cell_area > 0)) throw p.error("cells_around", "the grid has a cell of non-positive area");
    flow_ = std::make_unique<SectionFlow>(source.grid, f, s);
  }

  Loads initialize(const Motion& m0) override {
    const ForceCoefficients k = flow_->initialize(m0);
    if (flow_->settings().steady_mode || flow_->settings().steady_start) {
      const SolveReport& r = flow_->report();
      std::ostringstream s;
      s << "steady flow at the initial pose: " << r.iterations << " iterations, residual down "
        << std::log10(r.first_residual / r.final_residual) << " orders; cl = " << k.cl << ", cd = " << k.cd
        << ", cm = " << k.cm;
      (r.converged ? log_->info(s.str()) : log_->warn(s.str() + " (not converged: raise steady_iterations)"));
    }
    return section_loads(k, flow_->reference());
  }

  Loads advance(const Step& step) override {
    const ForceCoefficients k = flow_->trial(step);
    const SolveReport& r = flow_->trial_report();
    if (log_ && !r.converged && unconverged_warnings_ < 5) {
      std::ostringstream s;
      s << "t = " << step.t + step.dt << " s: the inner iterations stopped at " << r.iterations << " with the residual down "
        << std::log10(r.first_residual / r.final_residual) << " orders"
        << (++unconverged_warnings_ == 5 ? " (no more of these warnings)" : "");
      log_->warn(s.str());
    }
    return section_loads(k, flow_->reference());
  }

  void commit() override {
    flow_->commit();
    const SolveReport& r = flow_->report();
    if (!r.converged && stop_on_unconverged_)
      throw Unstable("aerodynamics plugin 'aero_euler': the inner iterations stopped at " + std::to_string(r.iterations) +
                     " with the residual down " + std::to_string(std::log10(r.first_residual / r.final_residual)) +
                     " orders ([aerodynamics] on_unconverged = \"error\")");
  }

  // Implicit in real time: any step is stable (accuracy is the case's business).
  double stable_dt() const override { return std::numeric_limits<double>::infinity(); }

  void parameters(ScalarSink& out) const override { out.add("cells", cells_); }

  void scalars(ScalarSink& out) const override {
    const ForceCoefficients& k = flow_->coefficients();
    out.add("cl", k.cl);
    out.add("cd", k.cd);
    out.add("cm", k.cm);  // nose-up about the elastic axis, on the chord
    out.add("inner_iterations", flow_->report().iterations);
    out.add("inner_residual", flow_->report().final_residual);
    out.add("inner_converged", flow_->report().converged ? 1.0 : 0.0);
    out.add("entropy_error", entropy_error(flow_->metrics(), flow_->state()));  // rms of s / s_inf - 1
  }

  void fields(FieldSink& out) const override {
    const SectionPose pose = flow_->pose();
    out.add("flow", flow_dataset(flow_->metrics(), pose, flow_->state(), flow_->reference()));
    out.add("outline", outline_dataset(flow_->metrics(), pose, flow_->state(), flow_->reference()));
  }

  // Surface Cp at every output step into the HDF5 history (/profiles/aerodynamics/...), at the wall
  // nodes in the grid's order around the wall, with where those nodes are on the section (body
  // frame, chords; x from the leading edge), so that a plot needs nothing but the file.
  void profiles(ProfileSink& out) const override {
    const BodyMetrics& m = flow_->metrics();
    out.add("surface_cp", wall_node_cp(m, flow_->state(), flow_->reference().mach));
    out.add("surface_x_over_c", m.wall_node_chord);
    out.add("surface_y_over_c", std::vector<double>(m.node_y.begin(), m.node_y.begin() + m.ni));
  }

  void save_state(StateStore& s) const override { flow_->save(s); }
  void load_state(const StateStore& s) override { flow_->load(s); }

 private:
  const Log* log_ = nullptr;
  std::unique_ptr<SectionFlow> flow_;
  double cells_ = 0;
  int unconverged_warnings_ = 0;
  bool stop_on_unconverged_ = false;
};

}  // namespace
}  // namespace sloshwing::aero_euler

SLOSHWING_PLUGIN(sloshwing::aero_euler::AeroEuler, "aero_euler", "1.0")
