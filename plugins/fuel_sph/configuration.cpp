// The fuel_sph plugin's configuration read from its keys: the tank, fill and fuel density as every
// fuel plugin reads them ([fuel], [fuel.tank]: sloshwing/toolkit/fuel_tank.hpp) and this model's
// own settings in [fuel.fuel_sph]. The keys are declared once, in fuel_sph_keys.hpp; `sloshwing
// plugins --keys fuel_sph` lists them and plugins/fuel_sph/README.md carries their table. Lengths
// are in metres, in body coordinates from the reference point.
#include "configuration.hpp"
#include "fuel_sph_keys.hpp"

#include <sloshwing/toolkit/memory_limit.hpp>

#include <cmath>
#include <sstream>

namespace sloshwing::fuel_sph {
namespace {

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

SphConfiguration read_configuration(const Params& p, const Context& ctx) {
  SphConfiguration cfg;
  const FuelTank fuel = read_fuel_tank(p, ctx);
  // Everything else is this model's own, in [fuel.fuel_sph] (Params::model_table).
  const Params& m = p.model_table(keys::model);
  cfg.tank = fuel.geometry;
  cfg.fill_fraction = fuel.fill;
  const Box box = cfg.tank.bounding_box();
  const double width = box.x_max - box.x_min, height = box.y_max - box.y_min;
  const double g = ctx.reference.gravity;

  // Resolution: dx, or particles across the tank's width (default 40, so that a case written for
  // another fuel model runs as it is).
  if (keys::dx.given(m) && keys::particles_across.given(m))
    throw keys::dx.error(m, "give one of dx [m] and particles_across (particles across the tank's width), not both");
  const std::string dx_key = keys::dx.given(m) ? keys::dx.name : keys::particles_across.name;
  const double dx = keys::dx.given(m) ? keys::dx.read(m) : width / static_cast<double>(keys::particles_across.read(m));
  // h = 2 dx (the paper gives no value): a fuel at rest on the initial square lattice stays on it.
  // With 1.3, 1.5 or 1.7 dx the compressed lattice is unstable and rearranges after about a
  // second, the particles reaching 2-8 cm/s in a 0.3 m deep tank, against about 5 mm/s of
  // residual acoustic motion with 2 dx. It also makes the kernel-gradient sum on the lattice
  // exact to 0.1 % (1.3 dx: 2.6 %). The cost is about 50 neighbours and 4 wall layers instead of
  // 28 and 3, partly repaid by the longer stable time step.
  cfg.h_factor = keys::h_factor.read(m);
  // The lattice is counted before it is made: a spacing far too fine would otherwise take all the
  // machine's memory before anything could say so (about 400 bytes per particle).
  const double lattice_nodes = (width / dx + 12) * (height / dx + 12);
  const double bytes = 400.0 * lattice_nodes, limit = toolkit::memory_limit_bytes(ctx);
  if (lattice_nodes > 5e7 || bytes > limit)
    throw m.error(dx_key, "dx = " + str(dx) + " m would lay about " + str(lattice_nodes) +
                              " lattice nodes in a tank of " + str(width) + " x " + str(height) + " m, about " +
                              toolkit::gigabytes(bytes) + " (the limit is 5e7 nodes and " + toolkit::gigabytes(limit) +
                              ", the memory limit: --memory-limit raises it)");
  if (width < 3 * dx || height < 3 * dx)
    throw m.error(dx_key,
                  "dx = " + str(dx) + " m is too coarse for a tank of " + str(width) + " x " + str(height) + " m");

  // Fluid at t = 0.
  const double depth = fuel.column ? fuel.column_height : fuel.level - box.y_min;
  if (fuel.column) {
    if (fuel.column_width < 3 * dx)
      throw m.error(dx_key, "dx = " + str(dx) + " m gives fewer than 3 particles across the column");
    cfg.fill.kind = FillSpec::Kind::column;
    cfg.fill.column_width = fuel.column_width;
    cfg.fill.column_height = fuel.column_height;
    if (keys::initial_wave_amplitude.given(m))
      throw keys::initial_wave_amplitude.error(m, "applies to a level fill (fill or fill_volume), not to a column");
  } else {
    cfg.fill.level = fuel.level;
    const double a = keys::initial_wave_amplitude.read(m);
    if (std::abs(a) > 0 && !(std::abs(a) < depth - dx && std::abs(a) < box.y_max - cfg.fill.level))
      throw keys::initial_wave_amplitude.error(m, "the tilted surface must stay inside the tank and above its floor");
    cfg.fill.wave_amplitude = a;
    // Level at the initial pose by default: fuel held at rest in a tilted tank has settled.
    cfg.fill.level_at_initial_pose = keys::initial_surface.read(m);
    if (a != 0 && keys::initial_surface.given(m))
      throw keys::initial_surface.error(m,
                                        "a fill with initial_wave_amplitude starts with that wave in the tank's frame");
  }
  if (depth < 3 * dx)
    throw m.error(dx_key,
                  "dx = " + str(dx) + " m gives fewer than 3 particles across the fill depth of " + str(depth) + " m");

  // Sound speed: ten times the largest expected speed (Monaghan 1994), which by default is that of
  // free fall over the tank's height, sqrt(2 g H), plus any speed the motion adds (max_speed).
  const double max_speed = keys::max_speed.read(m);
  const double expected = std::sqrt(2 * g * height) + max_speed;
  double c0 = 10 * expected;
  if (keys::sound_speed.given(m)) {
    c0 = keys::sound_speed.read(m);
    if (c0 < 10 * expected)
      cfg.warnings.push_back("sound_speed = " + str(c0) + " m/s is below ten times the expected largest speed (" +
                             str(expected) + " m/s): density errors will exceed 1 %");
  }
  if (!(c0 > 0)) throw keys::sound_speed.error(m, "without gravity, give sound_speed or max_speed");

  // The paper's physical fuel properties; at coarse resolution the physical viscosity of fuel is
  // far below the numerical dissipation, and a larger (artificial) value may be given.
  const double rho0 = fuel.density;
  const double nu = keys::viscosity.read(m);
  cfg.settings = make_settings(dx, cfg.h_factor, rho0, c0, nu, g);
  cfg.settings.physics.delta = keys::delta_sph.read(m);
  // Dynamic by default: it conserves energy exactly; wall_pressure.hpp says what it costs in
  // accuracy and what the extrapolated walls cost in energy.
  cfg.settings.physics.walls = keys::walls.read(m);

  cfg.settings.scheme = keys::integrator.read(m);
  // The paper states no tolerance. 1e-8 (of dx, and of rho0, per fixed-point pass) takes 3-4
  // passes per substep at the time step used here; in a tank 1 m wide and 0.3 m deep at rest,
  // 1e-6 (2 passes) let the total energy rise by 3e-5 J/m in a second, 1e-8 kept it falling.
  // Monaghan's 0.25 by default, validated with both integrators; the dam break on the accuracy
  // plateau takes 0.4 with the symplectic scheme (cases/dam_break.toml).
  cfg.settings.courant = keys::courant.read(m);
  cfg.settings.load_sampling = keys::loads.read(m);
  cfg.settings.smooth_substep_motion = keys::substep_motion.read(m);
  cfg.load_scale = keys::load_scale.read(m);
  cfg.scale_sloshing_only = keys::load_scale_part.read(m);
  // The kept pairs (pair_list.hpp) leave the cell lists of the extrapolated walls' search stale.
  cfg.settings.physics.skin = keys::neighbour_skin.read(m) * cfg.settings.physics.kernel.h();
  if (cfg.settings.physics.skin > 0 && cfg.settings.physics.walls == WallModel::extrapolated)
    throw keys::neighbour_skin.error(
        m, "kept pairs need walls = \"dynamic\"; give neighbour_skin = 0 with extrapolated walls");
  cfg.settings.newmark_tolerance = keys::newmark_tolerance.read(m);
  cfg.settings.newmark_max_iterations = static_cast<int>(keys::newmark_max_iterations.read(m));

  cfg.settings.density_min_ratio = keys::density_min_ratio.read(m);
  cfg.settings.density_max_ratio = keys::density_max_ratio.read(m);
  cfg.settings.sloshing_speed = keys::sloshing_speed.read(m, 1e-3 * c0);

  // Gauges in the tank's frame.
  if (keys::pressure_probes.given(m)) {
    for (const auto& row : keys::pressure_probes.read(m)) {
      const Point q{row[0], row[1]};
      if (!cfg.tank.contains(q))
        throw keys::pressure_probes.error(m, "the point [" + str(q.x) + ", " + str(q.y) + "] is outside the tank");
      cfg.pressure_probes.push_back(q);
    }
  }
  if (keys::level_probes.given(m)) {
    // Bounded by the tank, known only here.
    for (double x : m.get_vector(keys::level_probes.name, Bounds::closed(box.x_min, box.x_max)))
      cfg.level_probes.push_back(x);
  }
  return cfg;
}

}  // namespace sloshwing::fuel_sph
