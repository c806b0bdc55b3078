#pragma once
// Weakly compressible SPH fuel in a tank carried by a moving rigid body: the committed and
// trial particle states, the subcycled trial step the coupling asks for, and the loads on the
// tank. Everything here is independent of the plugin interface's Params and outputs, so that the
// unit tests drive it directly.
//
// A trial step starts from a copy of the committed state, renumbers the fluid cell by cell and
// takes `substeps` substeps; before each, the wall particles are placed rigidly at the tank's
// interpolated pose at the substep's end. The loads it hands on are the last substep's, or the
// substeps' mean, alone or carried to the step's end (Settings::load_sampling).
#include "cell_list.hpp"
#include "centred_load.hpp"
#include "diagnostics.hpp"
#include "fuel_sph_keys.hpp"
#include "particle_layout.hpp"
#include "sph_equations.hpp"
#include "stability_checks.hpp"
#include "tank_geometry.hpp"
#include "time_integrators.hpp"

#include <sloshwing/motion.hpp>
#include <sloshwing/plugin.hpp>
#include <sloshwing/toolkit/smooth_substep_motion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace sloshwing::fuel_sph {

struct SolverSettings {
  SphPhysics physics;
  double dx = 0.01;     // lattice spacing of the initial particles [m]
  int wall_layers = 4;  // ceil(2h / dx): the kernel support
  // The defaults are the keys' (fuel_sph_keys.hpp), so that each stands in one place.
  Scheme scheme = keys::integrator.fallback.value();
  double courant = keys::courant.fallback.value();  // the acoustic and force criteria's constant (stable_dt)
  // The loads a coupled step returns: the wall loads after its last substep (the paper's); their
  // mean over the ends of its substeps, which does not alias the short spikes of a slam, nor the
  // fuel's ringing after each turn of the tank's path, onto whichever substep ends the step, but
  // stands for the step's middle; or that mean carried to the step's end (model_choices.hpp).
  LoadSampling load_sampling = keys::loads.fallback.value();
  // The tank's path over the substeps: linear in the pose (Step::motion_after_substep), or cubic
  // Hermite, without kinks at the step's ends (toolkit/smooth_substep_motion.hpp).
  bool smooth_substep_motion = keys::substep_motion.fallback.value();
  double newmark_tolerance = keys::newmark_tolerance.fallback.value();  // see configuration.cpp
  int newmark_max_iterations = static_cast<int>(keys::newmark_max_iterations.fallback.value());
  double density_min_ratio = keys::density_min_ratio.fallback.value();
  double density_max_ratio = keys::density_max_ratio.fallback.value();
  double sloshing_speed = 0.01;  // threshold of the sloshing mass [m/s]
};

// Settings from the primary choices: spacing, h / dx, reference density, sound speed, viscosity,
// gravity. Every particle has the mass rho0 dx^2 of its lattice cell.
inline SolverSettings make_settings(double dx, double h_factor, double rho0, double c0, double nu, double gravity) {
  SolverSettings s;
  s.dx = dx;
  s.physics.kernel = WendlandKernel(h_factor * dx);
  s.physics.eos = TaitEquation(rho0, c0);
  s.physics.particle_mass = rho0 * dx * dx;
  s.physics.viscosity = nu;
  s.physics.gravity = gravity;
  s.wall_layers = static_cast<int>(std::ceil(2.0 * h_factor - 1e-9));
  return s;
}

struct StepSummary {
  PairCounts pairs;              // at the last substep
  int most_iterations = 1;       // of any substep (Newmark fixed-point passes)
  int unconverged_substeps = 0;  // Newmark substeps that hit the iteration limit
};

class SphSolver {
 public:
  SphSolver(SolverSettings settings, TankGeometry tank, const FillSpec& fill)
      : settings_(settings),
        tank_(std::move(tank)),
        equations_(settings.physics),
        layout_(make_layout(tank_, settings.dx, settings.wall_layers, fill)),
        level_at_initial_pose_(fill.kind == FillSpec::Kind::level && fill.wave_amplitude == 0 &&
                               fill.level_at_initial_pose) {
    if (settings_.scheme == Scheme::newmark)
      integrator_ = NewmarkIntegrator(settings_.newmark_tolerance, settings_.newmark_max_iterations, settings_.dx);
    limits_ = {settings_.physics.eos.reference_density(), settings_.density_min_ratio, settings_.density_max_ratio,
               tank_.bounding_box(), settings_.physics.kernel.support()};
  }

  const SolverSettings& settings() const { return settings_; }
  const TankGeometry& tank() const { return tank_; }
  const ParticleLayout& layout() const { return layout_; }
  std::size_t fluid_count() const { return layout_.fluid.size(); }
  std::size_t wall_count() const { return layout_.walls.size(); }

  // The state at t = 0: fluid at rest relative to the tank at the pose m0 with hydrostatic density
  // (a level fill refilled level at that pose unless the case keeps the drawn one), wall particles
  // at the density of the depth they are at where they touch the fluid (so the walls hold the
  // fluid from the first step), rho0 elsewhere.
  Loads initialize(const Motion& m0) {
    const TaitEquation& eos = settings_.physics.eos;
    const double g = settings_.physics.gravity;
    if (level_at_initial_pose_) layout_.level_in([&](Point p) { return body_point(m0, p.x, p.y).y; });
    Particles& s = committed_;
    s.fluid_count = fluid_count();
    s.resize(fluid_count() + wall_count());
    for (std::size_t i = 0; i < fluid_count(); ++i) {
      const PointKinematics k = body_point(m0, layout_.fluid[i].x, layout_.fluid[i].y);
      s.x[i] = k.x;
      s.y[i] = k.y;
      s.vx[i] = k.vx;
      s.vy[i] = k.vy;
      s.rho[i] = eos.hydrostatic_density(layout_.fluid_depth[i], g);
      s.id[i] = static_cast<std::int32_t>(i);
    }
    committed_motion_ = m0;
    place_walls(s, m0);
    initial_wall_densities(s);
    const Box domain = domain_at(m0);
    equations_.forget_pairs();
    committed_summary_.pairs = equations_.evaluate(s, domain, s.rates);
    take_wall_densities(s);
    committed_loads_ = wall_loads(s, m0);
    committed_mean_.reset();  // a fresh start: the first step's centred load starts from this one
    initial_energies_ = energies(s, settings_.physics.particle_mass, g, eos, walls_hold_energy());
    check_state(s, limits_, m0, 0.0);
    trial_ = committed_;
    trial_motion_ = committed_motion_;
    trial_loads_ = committed_loads_;
    trial_summary_ = committed_summary_;
    return committed_loads_;
  }

  Loads advance(const Step& step) {
    trial_ = committed_;
    trial_summary_ = StepSummary{};
    const double dt = step.substep_dt();
    Motion pose = step.begin;
    const bool averaged = settings_.load_sampling != LoadSampling::last_substep;
    Loads sum;  // of the substeps' wall loads, for the averaged samplings
    // The tank's path over the substeps: the pose interpolated linearly (Step's), or without kinks
    // at the step's ends (toolkit/smooth_substep_motion.hpp says why that matters to the loads).
    const bool smooth = settings_.smooth_substep_motion;
    auto motion_after = [&](int k) {
      return smooth ? smooth_motion_after_substep(step, k) : step.motion_after_substep(k);
    };
    for (int k = 1; k <= step.substeps; ++k) {
      const Motion next = motion_after(k);
      const Box domain = domain_at(next);
      // Renumbered once per trial: within one coupled step the fluid moves a small part of a cell,
      // so the order stays as good for the cell lists as if it were sorted every substep.
      if (k == 1) {
        sorter_.build(trial_.x.data(), trial_.y.data(), trial_.fluid_count, settings_.physics.kernel.support(), domain);
        trial_.reorder_fluid(sorter_.order());
        equations_.forget_pairs();
      }
      const Motion before = pose;
      pose = next;
      auto walls_at = [&](Particles& s, double fraction) {
        if (fraction == 1.0)
          place_walls(s, pose);
        else
          place_walls(s, smooth ? smooth_motion_within_step(step, (k - 1 + fraction) / step.substeps)
                                : interpolate(before, pose, fraction));
      };
      const SubstepReport r = std::visit(
          [&](auto& integrator) { return integrator.step(trial_, dt, equations_, domain, walls_at); }, integrator_);
      take_wall_densities(trial_);
      trial_summary_.pairs = r.pairs;
      trial_summary_.most_iterations = std::max(trial_summary_.most_iterations, r.iterations);
      if (!r.converged) ++trial_summary_.unconverged_substeps;
      check_state(trial_, limits_, pose, step.t + k * dt);
      if (averaged) sum += wall_loads(trial_, pose);
    }
    trial_motion_ = pose;
    trial_mean_ = step_mean(sum, step.substeps, step.dt);
    switch (settings_.load_sampling) {
      case LoadSampling::last_substep: trial_loads_ = wall_loads(trial_, pose); break;
      case LoadSampling::step_average: trial_loads_ = trial_mean_.loads; break;
      case LoadSampling::step_centred:
        trial_loads_ = centred_load(trial_mean_, committed_mean_, committed_loads_, step.dt);
        break;
    }
    return trial_loads_;
  }

  void commit() {
    std::swap(committed_, trial_);
    committed_motion_ = trial_motion_;
    committed_loads_ = trial_loads_;
    // Kept only where the next step needs it, so that the other choices' restart files are as before.
    if (settings_.load_sampling == LoadSampling::step_centred) committed_mean_ = trial_mean_;
    committed_summary_ = trial_summary_;
  }

  // The largest stable substep at the committed state (Monaghan's criteria, with the constants
  // of the brief by default): acoustic CFL C h / (c + |v|max), with c the largest particle sound
  // speed (c0 (rho/rho0)^3, slightly above c0 in compressed fluid); force C sqrt(h / |a|max);
  // viscous diffusion 0.125 h^2 / nu; C = courant (0.25).
  double stable_dt() const {
    const Particles& s = committed_;
    const double h = settings_.physics.kernel.h();
    double v2 = 0, a2 = 0, c = settings_.physics.eos.reference_sound_speed();
    for (std::size_t i = 0; i < s.fluid_count; ++i) {
      v2 = std::max(v2, s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
      a2 = std::max(a2, s.rates.ax[i] * s.rates.ax[i] + s.rates.ay[i] * s.rates.ay[i]);
      c = std::max(c, settings_.physics.eos.sound_speed(s.rho[i]));
    }
    const double C = settings_.courant;
    double dt = C * h / (c + std::sqrt(v2));
    if (a2 > 0) dt = std::min(dt, C * std::sqrt(h / std::sqrt(a2)));
    if (settings_.physics.viscosity > 0) dt = std::min(dt, 0.125 * h * h / settings_.physics.viscosity);
    return dt;
  }

  const Particles& committed() const { return committed_; }
  const Particles& trial() const { return trial_; }
  const Motion& committed_motion() const { return committed_motion_; }
  const Loads& committed_loads() const { return committed_loads_; }
  // The last committed step's mean substep load (load_sampling = step_centred carries the next
  // step's mean on from it); none before a step has been committed since the state was built.
  const std::optional<StepMean>& committed_step_mean() const { return committed_mean_; }
  const StepSummary& committed_summary() const { return committed_summary_; }
  const Energies& initial_energies() const { return initial_energies_; }
  Energies committed_energies() const {
    return energies(committed_, settings_.physics.particle_mass, settings_.physics.gravity, settings_.physics.eos,
                    walls_hold_energy());
  }

  // Dynamic wall particles store compression energy; extrapolated ones have no state.
  bool walls_hold_energy() const { return settings_.physics.walls == WallModel::dynamic; }

  // Restart: the committed state as saved (particles with their rates, the pose they were at, the
  // loads then and the initial energies the scalars are measured from).
  void restore(const Particles& s, const Motion& motion, const Loads& loads, const Energies& initial,
               std::optional<StepMean> mean = std::nullopt) {
    if (s.fluid_count != fluid_count() || s.size() != fluid_count() + wall_count())
      throw std::invalid_argument("restart state has " + std::to_string(s.fluid_count) + " fluid and " +
                                  std::to_string(s.size() - s.fluid_count) + " wall particles; the case makes " +
                                  std::to_string(fluid_count()) + " and " + std::to_string(wall_count()));
    committed_ = trial_ = s;
    equations_.forget_pairs();
    committed_motion_ = trial_motion_ = motion;
    committed_loads_ = trial_loads_ = loads;
    committed_mean_ = mean;
    initial_energies_ = initial;
    committed_summary_ = trial_summary_ = StepSummary{};
  }

 private:
  // Wall particles at the tank's pose, with their rigid velocities and accelerations.
  void place_walls(Particles& s, const Motion& pose) const {
    const std::size_t nf = s.fluid_count, nw = wall_count();
    s.wall_ax.resize(nw);
    s.wall_ay.resize(nw);
    const BodyFrame body(pose);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < nw; ++k) {
      const PointKinematics p = body.point(layout_.walls[k].x, layout_.walls[k].y);
      s.x[nf + k] = p.x;
      s.y[nf + k] = p.y;
      s.vx[nf + k] = p.vx;
      s.vy[nf + k] = p.vy;
      s.wall_ax[k] = p.ax;
      s.wall_ay[k] = p.ay;
    }
  }

  // Under the extrapolated model a wall particle's density is whatever the last evaluation
  // extrapolated (for output and the density checks); under the dynamic model it is a state.
  void take_wall_densities(Particles& s) const {
    if (settings_.physics.walls != WallModel::extrapolated) return;
    const std::vector<double>& rho = equations_.extrapolated_wall_densities();
    std::copy(rho.begin(), rho.end(), s.rho.begin() + static_cast<std::ptrdiff_t>(s.fluid_count));
  }

  void initial_wall_densities(Particles& s) {
    const TaitEquation& eos = settings_.physics.eos;
    const double support2 = settings_.physics.kernel.support_squared();
    sorter_.build(s.x.data(), s.y.data(), s.fluid_count, settings_.physics.kernel.support(),
                  domain_at(committed_motion_));
    const std::size_t nf = s.fluid_count;
    for (std::size_t k = 0; k < wall_count(); ++k) {
      const std::size_t i = nf + k;
      // The deepest fluid within the kernel support sets the wall's hydrostatic head: the head
      // at the wall's own height below the free surface above that fluid.
      double depth = -1;
      sorter_.for_each_candidate(s.x[i], s.y[i], [&](std::uint32_t j) {
        const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
        if (dx * dx + dy * dy < support2) depth = std::max(depth, layout_.fluid_depth[j] + (s.y[j] - s.y[i]));
      });
      s.rho[i] = depth > 0 ? eos.hydrostatic_density(depth, settings_.physics.gravity) : eos.reference_density();
      s.id[i] = static_cast<std::int32_t>(i);
    }
  }

  // The grid box for the cell lists at a pose: the tank's bounding box with its wall layers and
  // the 2h a particle may stray, rotated with the body.
  Box domain_at(const Motion& pose) const {
    const Box b = tank_.bounding_box().expanded((settings_.wall_layers + 1) * settings_.dx +
                                                2 * settings_.physics.kernel.support());
    Box out{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Point& c :
         {Point{b.x_min, b.y_min}, Point{b.x_max, b.y_min}, Point{b.x_max, b.y_max}, Point{b.x_min, b.y_max}}) {
      const PointKinematics p = body_point(pose, c.x, c.y);
      out.x_min = std::min(out.x_min, p.x);
      out.x_max = std::max(out.x_max, p.x);
      out.y_min = std::min(out.y_min, p.y);
      out.y_max = std::max(out.y_max, p.y);
    }
    return out;
  }

  // Force and moment on the tank: the sum of the fluid's forces on the wall particles, the moment
  // about the body's reference point at this pose.
  Loads wall_loads(const Particles& s, const Motion& pose) const {
    const double m = settings_.physics.particle_mass;
    Loads l;
    for (std::size_t i = s.fluid_count; i < s.size(); ++i) {
      const double fx = m * s.rates.ax[i], fy = m * s.rates.ay[i];
      l.fx += fx;
      l.fy += fy;
      l.mz += moment_about(s.x[i] - pose.x, s.y[i] - pose.y, fx, fy);  // nose-up positive
    }
    return l;
  }

  SolverSettings settings_;
  TankGeometry tank_;
  SphEquations equations_;
  ParticleLayout layout_;
  bool level_at_initial_pose_;
  StateLimits limits_;
  std::variant<SymplecticIntegrator, NewmarkIntegrator> integrator_;
  CellList sorter_;
  Particles committed_, trial_;
  Motion committed_motion_, trial_motion_;
  Loads committed_loads_, trial_loads_;
  std::optional<StepMean> committed_mean_;  // the last step's mean substep load (step_centred)
  StepMean trial_mean_;
  StepSummary committed_summary_, trial_summary_;
  Energies initial_energies_;
};

}  // namespace sloshwing::fuel_sph
