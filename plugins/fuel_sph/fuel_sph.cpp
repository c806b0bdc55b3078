// Fuel plugin "fuel_sph": weakly compressible SPH (the paper's section 2) of the fuel in a tank
// carried by the body. Keys: see configuration.cpp. The solver is in sph_solver.hpp.
//
// Boundary treatment: boundary particles fixed in the body and moved rigidly with it, the paper's
// "fixed particles". By default their density evolves by the same continuity equation as the
// fluid's and their pressure follows from it (dynamic boundary particles, Crespo et al. 2007), so
// the wall pushes back exactly as hard as the fluid is pressed against it, with no wall normals,
// no extrapolation and no special case at corners, baffles or polygon vertices, and the energy
// the fluid gives the walls is stored in them. With `walls = "extrapolated"` their pressure is
// continued from the fluid instead (wall_pressure.hpp: more accurate sloshing, inexact energy).
// The loads are the sum of the pair forces on the wall particles, which is what makes the
// fluid-body energy balance of the paper (section 4) hold.
#include "configuration.hpp"
#include "fuel_sph_keys.hpp"
#include "probes.hpp"
#include "snapshots.hpp"
#include "sph_solver.hpp"

#include <sloshwing/sloshwing.hpp>
#include <sloshwing/toolkit/rigid_fuel_loads.hpp>

#include <array>
#include <memory>
#include <sstream>
#include <type_traits>
#include <utility>

namespace sloshwing::fuel_sph {
namespace {

// The restart arrays, one per particle quantity (fluid and walls), for reading or writing.
template <class P>
auto restart_arrays(P& s) {
  using Array = std::conditional_t<std::is_const_v<P>, const std::vector<double>, std::vector<double>>;
  return std::array<std::pair<const char*, Array*>, 8>{{{"x", &s.x},
                                                        {"y", &s.y},
                                                        {"vx", &s.vx},
                                                        {"vy", &s.vy},
                                                        {"rho", &s.rho},
                                                        {"ax", &s.rates.ax},
                                                        {"ay", &s.rates.ay},
                                                        {"drho", &s.rates.drho}}};
}

class FuelSph final : public Fuel {
 public:
  static KeyList keys() { return joined(fuel_tank::keys::declared.list(), keys::declared.list()); }

  void configure(const Params& p, const Context& ctx) override {
    log_ = ctx.log;
    SphConfiguration cfg = read_configuration(p, ctx);
    // A Newmark substep that ends at newmark_max_iterations passes its loads on ("warn", counted in
    // the scalar unconverged_substeps), or stops the run ("error", exit 3).
    stop_on_unconverged_ = keys::on_unconverged.read(p.model_table(keys::model));
    fill_ = cfg.fill_fraction;
    solver_ = std::make_unique<SphSolver>(cfg.settings, cfg.tank, cfg.fill);
    load_scale_ = cfg.load_scale;
    scale_sloshing_only_ = cfg.scale_sloshing_only;
    pressure_probes_ = cfg.pressure_probes;
    level_probes_ = cfg.level_probes;
    if (solver_->fluid_count() < 1) throw p.error("fill", "no particle lies in the filled part of the tank");
    for (const auto& w : cfg.warnings) log_->warn(w);
    const SolverSettings& s = solver_->settings();
    std::ostringstream m;
    m << solver_->fluid_count() << " fluid and " << solver_->wall_count() << " wall particles (" << s.wall_layers
      << " layers), dx = " << s.dx << " m, h = " << s.physics.kernel.h()
      << " m, c0 = " << s.physics.eos.reference_sound_speed() << " m/s, fuel mass "
      << solver_->fluid_count() * s.physics.particle_mass << " kg/m, integrator "
      << (s.scheme == Scheme::newmark ? "newmark" : "symplectic") << ", walls "
      << (s.physics.walls == WallModel::extrapolated ? "extrapolated" : "dynamic");
    log_->info(m.str());
    if (load_scale_ != 1)
      log_->warn("the loads handed on are the " + std::string(scale_sloshing_only_ ? "rigid fuel's" : "fuel's weight") +
                 " plus " + std::to_string(load_scale_) +
                 " times the rest of the SPH loads ([fuel.fuel_sph] "
                 "load_scale): not the physical coupling");
  }

  // The particles as laid out, at rest in the body's reference pose: point masses, so the inertia
  // is that of the fluid the solver moves, sum m r^2.
  MassProperties mass_at_rest() const override {
    const double m = solver_->settings().physics.particle_mass;
    MassProperties out;
    for (const Point& q : solver_->layout().fluid) {
      out.mass += m;
      out.x += m * q.x;
      out.y += m * q.y;
      out.inertia += m * (q.x * q.x + q.y * q.y);
    }
    out.x /= out.mass;
    out.y /= out.mass;
    out.density = solver_->settings().physics.eos.reference_density();
    return out;
  }

  void parameters(ScalarSink& out) const override {
    const SolverSettings& s = solver_->settings();
    out.add("fill", fill_);
    out.add("fuel_density", s.physics.eos.reference_density());
    out.add("fuel_mass", static_cast<double>(solver_->fluid_count()) * s.physics.particle_mass);
    out.add("particles", static_cast<double>(solver_->fluid_count()));
    out.add("dx", s.dx);
    out.add("sound_speed", s.physics.eos.reference_sound_speed());
  }

  Loads initialize(const Motion& m0) override { return handed_on(solver_->initialize(m0), m0); }
  Loads advance(const Step& step) override { return handed_on(solver_->advance(step), step.end); }

  void commit() override {
    solver_->commit();
    const int missed = solver_->committed_summary().unconverged_substeps;
    if (missed > 0 && stop_on_unconverged_)
      throw Unstable(
          "fuel plugin 'fuel_sph': " + std::to_string(missed) +
          " Newmark substeps of the step reached "
          "newmark_max_iterations without meeting newmark_tolerance ([fuel.fuel_sph] on_unconverged = \"error\")");
    if (missed > 0 && !warned_) {
      log_->warn(std::to_string(missed) +
                 " Newmark substeps reached newmark_max_iterations without meeting "
                 "newmark_tolerance (reported once; the scalar unconverged_substeps counts them each step, "
                 "on_unconverged = \"error\" stops the run instead)");
      warned_ = true;
    }
  }

  double stable_dt() const override { return solver_->stable_dt(); }

  // The fluid densities of the last trial, by particle id so that renumbering does not count as
  // change.
  std::vector<double> convergence_quantities() const override {
    const Particles& s = solver_->trial();
    std::vector<double> q(s.fluid_count);
    for (std::size_t i = 0; i < s.fluid_count; ++i) q[static_cast<std::size_t>(s.id[i])] = s.rho[i];
    return q;
  }

  void fields(FieldSink& sink) const override { write_snapshots(*solver_, sink); }

  // The solver's loads at the end motion `end` as the coupling receives them ([fuel.fuel_sph]
  // load_scale): as they are, or a part of them scaled, so that the paper's printed slosh index
  // (docs/fuelled-scenes.md, About S_f) can be tried. The part: the load less the fuel's weight at the pose (the
  // rigid fuel's load without motion, toolkit/rigid_fuel_loads.hpp), since a structure balances
  // the physical weight and a scaled one would only tip the section over; or the load less the
  // whole rigid fuel's load, its sloshing.
  Loads handed_on(const Loads& l, const Motion& end) const {
    if (load_scale_ == 1) return l;
    Motion pose;
    pose.x = end.x;
    pose.y = end.y;
    pose.theta = end.theta;
    const Loads kept =
        rigid_fuel_loads(mass_at_rest(), scale_sloshing_only_ ? end : pose, solver_->settings().physics.gravity);
    return {kept.fx + load_scale_ * (l.fx - kept.fx), kept.fy + load_scale_ * (l.fy - kept.fy),
            kept.mz + load_scale_ * (l.mz - kept.mz)};
  }

  void scalars(ScalarSink& out) const override {
    const SolverSettings& st = solver_->settings();
    const Energies e = solver_->committed_energies(), e0 = solver_->initial_energies();
    const Loads& l = solver_->committed_loads();
    const Particles& s = solver_->committed();
    // All four relative to t = 0, so that total = kinetic + potential + elastic.
    out.add("kinetic_energy", e.kinetic - e0.kinetic);
    out.add("potential_energy", e.potential - e0.potential);
    out.add("elastic_energy", e.elastic - e0.elastic);
    out.add("total_energy", e.total() - e0.total());
    out.add("sloshing_mass",
            sloshing_mass(s, st.physics.particle_mass, solver_->committed_motion(), st.sloshing_speed));
    out.add("wall_load", std::hypot(l.fx, l.fy));
    out.add("max_density_ratio", largest_fluid_density(s) / st.physics.eos.reference_density());
    out.add("neighbour_pairs", static_cast<double>(solver_->committed_summary().pairs.total()));
    out.add("newmark_iterations", static_cast<double>(solver_->committed_summary().most_iterations));
    out.add("unconverged_substeps", static_cast<double>(solver_->committed_summary().unconverged_substeps));
    const Motion& pose = solver_->committed_motion();
    const Point c = fluid_centre_of_mass(s, pose);
    out.add("centre_of_mass_x", c.x);
    out.add("centre_of_mass_y", c.y);
    const Box extent = fluid_extent(s, pose);
    out.add("fluid_x_min", extent.x_min);
    out.add("fluid_x_max", extent.x_max);
    out.add("fluid_y_min", extent.y_min);
    out.add("fluid_y_max", extent.y_max);
    const WendlandKernel& w = st.physics.kernel;
    for (std::size_t k = 0; k < pressure_probes_.size(); ++k)
      out.add("pressure_probe_" + std::to_string(k + 1),
              probe_pressure(s, w, st.physics.eos, st.physics.particle_mass, pose, pressure_probes_[k]));
    for (std::size_t k = 0; k < level_probes_.size(); ++k)
      out.add("level_probe_" + std::to_string(k + 1), probe_level(s, w, st.physics.particle_mass, st.dx, pose,
                                                                  level_probes_[k], solver_->tank().bounding_box()));
  }

  void save_state(StateStore& store) const override {
    const Particles& s = solver_->committed();
    store.put_integers("fluid_count", {static_cast<std::int64_t>(s.fluid_count)});
    store.put_integers("id", std::vector<std::int64_t>(s.id.begin(), s.id.end()));
    for (const auto& [name, array] : restart_arrays(s)) store.put(name, *array);
    store.put("motion", [&] {
      const auto a = solver_->committed_motion().as_array();
      return std::vector<double>(a.begin(), a.end());
    }());
    const Loads& l = solver_->committed_loads();
    store.put("loads", {l.fx, l.fy, l.mz});
    if (const std::optional<StepMean>& mean = solver_->committed_step_mean())
      store.put("step_mean_loads", {mean->loads.fx, mean->loads.fy, mean->loads.mz, mean->age});
    const Energies& e = solver_->initial_energies();
    store.put("initial_energies", {e.kinetic, e.potential, e.elastic});
  }

  void load_state(const StateStore& store) override {
    const auto& count = store.get_integers("fluid_count");
    const auto& ids = store.get_integers("id");
    if (count.size() != 1) throw InputError("restart state 'fluid_count' must hold one number");
    Particles s;
    s.resize(ids.size());
    s.fluid_count = static_cast<std::size_t>(count[0]);
    for (std::size_t i = 0; i < ids.size(); ++i) s.id[i] = static_cast<std::int32_t>(ids[i]);
    for (const auto& [name, array] : restart_arrays(s)) *array = store.get(name, ids.size());
    std::array<double, Motion::size> motion{};
    const auto& m = store.get("motion", Motion::size);
    std::copy(m.begin(), m.end(), motion.begin());
    const auto& l = store.get("loads", 3);
    const auto& e = store.get("initial_energies", 3);
    // The last step's mean substep load (load_sampling = step_centred); a restart file written
    // before it was saved, or before any step, has none, and the next step starts the line anew.
    std::optional<StepMean> mean;
    if (store.has("step_mean_loads")) {
      const auto& v = store.get("step_mean_loads", 4);
      mean = StepMean{Loads{v[0], v[1], v[2]}, v[3]};
    }
    try {
      solver_->restore(s, Motion::from_array(motion), Loads{l[0], l[1], l[2]}, Energies{e[0], e[1], e[2]}, mean);
    } catch (const std::invalid_argument& err) { throw InputError(err.what()); }
  }

 private:
  const Log* log_ = nullptr;
  std::unique_ptr<SphSolver> solver_;
  double load_scale_ = 1;
  bool scale_sloshing_only_ = false;
  std::vector<Point> pressure_probes_;
  std::vector<double> level_probes_;
  double fill_ = 0;
  bool warned_ = false, stop_on_unconverged_ = false;
};

}  // namespace
}  // namespace sloshwing::fuel_sph

SLOSHWING_PLUGIN(sloshwing::fuel_sph::FuelSph, "fuel_sph", "1.0")
