// Aerodynamics plugin "aero_euler": the compressible Euler equations around a NACA 64A010 section on
// a body-fitted O-grid that moves rigidly with the section. Cell-centred finite volumes with the JST
// scheme, BDF2 dual time stepping with a five-stage Runge-Kutta scheme in pseudo time (local time
// steps, implicit residual smoothing), slip wall and characteristic far field. The flow comes from
// [reference]: semichord, density, speed (or mach) and sound_speed, elastic_axis.
//
// Keys (all optional): aero_euler_keys.hpp, or `sloshwing plugins --keys aero_euler`.
// `initial` is ignored in steady mode, which always starts from the steady flow. A step is taken
// whole (the aerodynamics is not subcycled), with the grid at the pose of its end.
#include <sloshwing/toolkit/aerofoil.hpp>
#include <sloshwing/toolkit/memory_limit.hpp>
#include "aero_euler_keys.hpp"
#include "entropy_error.hpp"
#include "flow_output.hpp"
#include "grid_cache.hpp"
#include "grid_transfer.hpp"
#include "section_flow.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

namespace sloshwing::aero_euler {
namespace {

ConvergenceControl read_convergence(const Params& p, const IntegerKey& iterations, const NumberKey& drop) {
  ConvergenceControl c;
  c.max_iterations = static_cast<int>(iterations.read(p));
  c.drop_orders = drop.read(p);
  return c;
}

// A number of multigrid grids: as given (checked against the grid), or by default the most up to
// the key's fallback that the grid allows.
int read_grid_levels(const Params& p, const IntegerKey& key, const GridParameters& g) {
  const int preferred = static_cast<int>(key.fallback.value());
  if (!key.given(p)) {
    int levels = preferred;
    while (levels > 1 && !halves_to(g.cells_around, g.cells_normal, levels)) --levels;
    return levels;
  }
  const int levels = static_cast<int>(key.read(p));
  if (!halves_to(g.cells_around, g.cells_normal, levels))
    throw key.error(p, halving_rule(g.cells_around, g.cells_normal, levels));
  return levels;
}

class AeroEuler final : public Aerodynamics {
 public:
  // Every key of [aerodynamics], for `sloshwing plugins --keys` and the core's check after configure.
  static sloshwing::KeyList keys() { return keys::declared.list(); }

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
    // The solver is a compressible one, scaled by the speed of sound: below about Mach 0.05 its
    // pseudo-time steps are set by sound waves a hundred times faster than the flow and it no
    // longer converges (and at Mach 1e-308 its loads are not finite); above Mach 5 the far field
    // and the JST dissipation are outside what it was built and tested for.
    if (!(f.mach >= 0.05 && f.mach <= 5))
      throw InputError(
          SourceLocation{r.source, 0}, "[reference] mach (or speed)",
          who + " needs a free-stream Mach number from 0.05 to 5, the case gives " + std::to_string(f.mach));

    GridParameters g;
    g.cells_around = static_cast<int>(keys::cells_around.read(p));
    g.cells_normal = static_cast<int>(keys::cells_normal.read(p));
    if (g.cells_around % 2 != 0) throw keys::cells_around.error(p, "must be even (the leading edge is a grid node)");
    // About 1 KiB a cell with the coarser multigrid levels and the dual-time history (measured:
    // 0.82 KiB between 128 x 40 and 512 x 160), counted before anything is allocated.
    const double cells = double(g.cells_around) * double(g.cells_normal);
    if (const double bytes = 1024.0 * cells, limit = toolkit::memory_limit_bytes(ctx); bytes > limit)
      throw keys::cells_normal.error(p, std::to_string(g.cells_around) + " x " + std::to_string(g.cells_normal) +
                                            " cells would take about " + toolkit::gigabytes(bytes) +
                                            ", more than the memory limit of " + toolkit::gigabytes(limit) +
                                            " (--memory-limit raises it)");
    cells_ = cells;
    g.far_field_radius = keys::far_field_radius_chords.read(p);
    g.wall_spacing = keys::wall_spacing_chords.read(p);
    g.max_stretching = keys::max_stretching.read(p);

    FlowSettings s;
    s.steady_mode = keys::mode.read(p);
    s.steady_start = keys::initial.read(p);
    s.pseudo_time.cfl = keys::cfl.read(p);
    // The residual smoothing's strength is the CFL number over the largest the five-stage scheme
    // takes unsmoothed (about 3); it sets the local coefficients (residual_smoothing.hpp).
    s.pseudo_time.smoothing.cfl_ratio = keys::smoothing.read(p, s.pseudo_time.cfl / 3.0);
    s.pseudo_time.coefficient_refresh = static_cast<int>(keys::coefficient_refresh.read(p));
    s.dissipation.kappa2 = keys::kappa2.read(p);
    s.dissipation.kappa4 = keys::kappa4.read(p);
    s.dissipation.vacuum_fraction = keys::vacuum_fraction.read(p);
    s.inner = read_convergence(p, keys::inner_iterations, keys::inner_residual_drop);
    // A step whose inner iterations stop at their cap passes its loads on ("warn", counted in the
    // scalar inner_converged) or stops the run ("error", exit 3).
    stop_on_unconverged_ = keys::on_unconverged.read(p);
    s.extrapolated_start = keys::inner_start.read(p);
    s.warm_retrials = keys::retrial_start.read(p);
    s.steady = read_convergence(p, keys::steady_iterations, keys::steady_residual_drop);
    s.multigrid.levels = read_grid_levels(p, keys::multigrid_levels, g);
    s.inner_grids = read_grid_levels(p, keys::inner_multigrid_levels, g);
    s.multigrid.gamma = keys::multigrid_cycle.read(p);
    s.multigrid.coarse_eps2 = keys::multigrid_coarse_eps2.read(p);

    GridSource source;
    try {
      source = load_or_generate_grid(g, SymmetricAerofoil::naca64a010(), ctx.cache_dir);
    } catch (const GridKeyError& e) {
      throw p.error(e.key, e.what());  // the key the grid blames, a keys:: constant's name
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
    if (!(q.min_cell_area > 0)) throw keys::cells_around.error(p, "the grid has a cell of non-positive area");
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
    if (log_ && r.iterations > 0)  // a retrial at the motion of the last takes none: not logged
      log_->debug("t = " + std::to_string(step.t + step.dt) + " s: " + std::to_string(r.iterations) +
                  " inner iterations, residual " + std::to_string(r.first_residual) + " to " +
                  std::to_string(r.final_residual));
    if (log_ && !r.converged && unconverged_warnings_ < 5) {
      std::ostringstream s;
      s << "t = " << step.t + step.dt << " s: the inner iterations stopped at " << r.iterations
        << " with the residual down " << std::log10(r.first_residual / r.final_residual) << " orders"
        << (++unconverged_warnings_ == 5 ? " (no more of these warnings)" : "");
      log_->warn(s.str());
    }
    return section_loads(k, flow_->reference());
  }

  void commit() override {
    flow_->commit();
    const SolveReport& r = flow_->report();
    if (!r.converged && stop_on_unconverged_)
      throw Unstable("aerodynamics plugin 'aero_euler': the inner iterations stopped at " +
                     std::to_string(r.iterations) + " with the residual down " +
                     std::to_string(std::log10(r.first_residual / r.final_residual)) +
                     " orders ([aerodynamics] on_unconverged = \"error\")");
  }

  // Implicit in real time: any step is stable (accuracy is the case's business).
  double stable_dt() const override { return std::numeric_limits<double>::infinity(); }
  // retrial_start = "last_trial" (the default): a retrial's inner iterations start from the last
  // trial's flow (section_flow.cpp), so its loads agree with a start from the committed flow to the
  // inner tolerance.
  bool warm_retrials() const override { return flow_ && flow_->settings().warm_retrials; }
  void discard_trials() override {
    if (flow_) flow_->discard_trial();
  }

  void parameters(ScalarSink& out) const override { out.add("cells", cells_); }

  void scalars(ScalarSink& out) const override {
    const ForceCoefficients& k = flow_->coefficients();
    out.add("cl", k.cl);
    out.add("cd", k.cd);
    out.add("cm", k.cm);  // nose-up about the elastic axis, on the chord
    out.add("inner_iterations", flow_->report().iterations);
    out.add_work("inner_iterations_step", flow_->step_iterations());  // what the step's trials cost
    // Cell updates whose increment the positivity safeguard shortened in the step's trials (0 in
    // smooth flow).
    out.add_work("positivity_limited", double(flow_->step_limited_updates()));
    out.add_work("retried_solves", double(flow_->retried_solves()));  // in the run so far: smaller pseudo-time steps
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
