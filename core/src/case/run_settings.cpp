#include "case/run_settings.hpp"

#include <sloshwing/keys.hpp>

namespace sloshwing {
namespace {

// A choice key read as its value, with the settings struct's value as the default: each default
// stands in the struct alone.
template <class Value>
Value choice(const Params& p, const char* key, std::vector<std::pair<const char*, Value>> choices, Value fallback) {
  return EnumKey<Value>{.name = key, .choices = std::move(choices), .fallback = fallback}.read(p);
}

SimulationSettings read_simulation(const Params& p, const CaseFile& c) {
  SimulationSettings s;
  if (p.has("dt")) s.dt = p.get_number("dt", Bounds::positive());
  if (p.has("steps_per_period")) s.steps_per_period = p.get_integer("steps_per_period", 1);
  int lengths = 0;
  if (p.has("end_time")) {
    s.end_time = p.get_number("end_time", Bounds::positive());
    ++lengths;
  }
  if (p.has("periods")) {
    s.periods = p.get_number("periods", Bounds::positive());
    ++lengths;
  }
  if (p.has("steps")) {
    s.steps = p.get_integer("steps", 1);
    ++lengths;
  }
  s.output_dir = p.get_string_or("output_dir", s.output_dir.string());
  s.vtk_every = p.get_integer_or("vtk_every", s.vtk_every, 0);
  s.restart_every = p.get_integer_or("restart_every", s.restart_every, 0);
  s.memory_limit_gb = p.get_number("memory_limit_gb", s.memory_limit_gb, Bounds::closed(0, 1e6));
  s.name = p.get_string_or("name", std::filesystem::path(c.path).stem().string());
  if (s.name.empty() || s.name.find('/') != std::string::npos)
    throw p.error("name", "must be a plain name without '/'");
  for (const char* key : {"periods", "steps_per_period"})
    if (p.has(key)) {
      s.period_key = std::string("[simulation] ") + key;
      s.period_where = p.where(key);
    }
  // Unknown keys first: a misspelt "stpes" is better reported as such than as a missing "steps".
  p.reject_unused("[simulation]");

  if (s.dt && s.steps_per_period) throw p.error("steps_per_period", "give either dt or steps_per_period, not both");
  if (!s.dt && !s.steps_per_period) throw p.error("dt", "required (or steps_per_period)");
  s.step_key = std::string("[simulation] ") + (s.dt ? "dt" : "steps_per_period");
  s.step_where = p.where(s.dt ? "dt" : "steps_per_period");
  if (lengths == 0) throw p.error("end_time", "required (or periods, or steps)");
  if (lengths > 1)
    throw p.error(p.has("periods") ? "periods" : "steps", "give only one of end_time, periods and steps");
  return s;
}

CouplingSettings read_coupling(const Params* table) {
  CouplingSettings s;
  if (!table) return s;
  const Params& p = *table;
  s.max_iterations = p.get_integer_or("max_iterations", s.max_iterations, 1, 100000);
  s.tolerance = p.get_number("tolerance", s.tolerance, Bounds::open(0, 1));
  s.absolute_tolerance = p.get_number("absolute_tolerance", s.absolute_tolerance, Bounds::non_negative());
  s.relaxation = choice(p, "relaxation",
                        {{"aitken", RelaxationKind::aitken},
                         {"iqn_ils", RelaxationKind::iqn_ils},
                         {"constant", RelaxationKind::constant},
                         {"none", RelaxationKind::none}},
                        s.relaxation);
  s.group_scaling = choice(p, "relaxation_scaling", {{"groups", true}, {"none", false}}, s.group_scaling);
  s.iqn_reuse_steps = p.get_integer_or("iqn_reuse_steps", s.iqn_reuse_steps, 0, 100);
  s.load_models_side_by_side =
      choice(p, "load_models", {{"in_turn", false}, {"side_by_side", true}}, s.load_models_side_by_side);
  s.relaxation_factor = p.get_number("relaxation_factor", s.relaxation_factor, Bounds{0, 2, true, false});
  s.aitken_carry_over = choice(p, "aitken_start", {{"previous", true}, {"factor", false}}, s.aitken_carry_over);
  if (p.has("fuel_substeps")) {
    if (std::holds_alternative<std::string>(p.entries().at("fuel_substeps").value))
      p.get_choice("fuel_substeps", {"auto"});
    else
      s.fuel_substeps = p.get_integer("fuel_substeps", 1, 1000000);
  }
  s.fuel_dt_safety = p.get_number("fuel_dt_safety", s.fuel_dt_safety, Bounds{0, 1, true, false});
  s.fail_on_max_iterations =
      choice(p, "on_max_iterations", {{"warn", false}, {"error", true}}, s.fail_on_max_iterations);
  s.predictor = choice(p, "predictor",
                       {{"quadratic", Predictor::quadratic},
                        {"structure", Predictor::structure},
                        {"linear", Predictor::linear},
                        {"constant", Predictor::constant}},
                       s.predictor);
  s.measure = choice(p, "measure",
                     {{"paper", ConvergenceMeasureKind::paper},
                      {"interface", ConvergenceMeasureKind::interface},
                      {"motion", ConvergenceMeasureKind::motion}},
                     s.measure);
  s.tolerance_scale =
      choice(p, "tolerance_scale",
             {{"step", ToleranceScale::step}, {"first_iteration", ToleranceScale::first_iteration}}, s.tolerance_scale);
  s.fuel_in_iterations = choice(p, "fuel_in_iterations",
                                {{"full", FuelInIterations::full}, {"rigid_inertia", FuelInIterations::rigid_inertia}},
                                s.fuel_in_iterations);
  if (p.has("fuel_in_iterations")) s.fuel_in_iterations_where = p.where("fuel_in_iterations");
  p.reject_unused("[coupling]");
  return s;
}

}  // namespace

ReferenceScales read_reference(const Params* table, const CaseFile& c) {
  ReferenceScales r;
  r.source = c.path.string();
  if (!table) return r;
  const Params& p = *table;
  auto optional = [&](const char* key, double& out, Bounds b) {
    if (p.has(key)) out = p.get_number(key, b);
  };
  // Bounds that no real case leaves (docs/running.md, "Bad input is refused"): beyond them a case cannot
  // even be initialised, which is bad input rather than an unstable run.
  optional("semichord", r.semichord, Bounds{1e-4, 1e3, false, false});  // 0.1 mm to 1 km [m]
  optional("density", r.density, Bounds{1e-6, 1e4, false, false});      // [kg/m^3]
  optional("speed", r.speed, Bounds::closed(0, 1e4));                   // [m/s]
  optional("sound_speed", r.sound_speed, Bounds::closed(1, 1e5));       // [m/s]
  optional("gravity", r.gravity, Bounds::closed(0, 1e3));               // up to 100 g [m/s^2]
  optional("elastic_axis", r.elastic_axis, Bounds::closed(-100, 100));  // [semichords]
  // The paper fixes g b / c^2 (5.435e-4 in its section 6) rather than the semichord: with gravity
  // and the speed of sound it gives b.
  if (p.has("gravity_number")) {
    const double number = p.get_number("gravity_number", Bounds{0, 1, true, false});
    if (p.has("semichord"))
      throw p.error("gravity_number",
                    "give either semichord or gravity_number (g b / c^2, which fixes the semichord), not both");
    const double sound = r.require(r.sound_speed, "sound_speed", "[reference] gravity_number");
    if (!(r.gravity > 0)) throw p.error("gravity_number", "needs gravity > 0");
    r.semichord = number * sound * sound / r.gravity;
  }
  if (p.has("mach")) {
    const double mach = p.get_number("mach", Bounds::closed(0, 10));
    if (p.has("speed")) throw p.error("mach", "give either speed or mach, not both");
    r.speed = mach * r.require(r.sound_speed, "sound_speed", "[reference] mach");
  }
  p.reject_unused("[reference]");
  return r;
}

RunSettings read_run_settings(const CaseFile& c) {
  RunSettings s;
  const Params* simulation = c.table("simulation");
  if (!simulation) throw InputError(SourceLocation{c.path.string(), 0}, "[simulation]", "required table is missing");
  s.simulation = read_simulation(*simulation, c);
  s.coupling = read_coupling(c.table("coupling"));
  s.reference = read_reference(c.table("reference"), c);

  s.roles = read_roles(c);
  s.plugin_path = read_plugin_path(c);
  return s;
}

std::vector<RoleSelection> read_roles(const CaseFile& c) {
  std::vector<RoleSelection> roles;
  for (Role role : {Role::structure, Role::aerodynamics, Role::fuel}) {  // the scene's order
    const Params* t = c.table(role_name(role));
    if (!t) {
      if (role == Role::structure)
        throw InputError(
            SourceLocation{c.path.string(), 0}, "[structure]",
            "required table is missing: every scene has a structure (use plugin = \"prescribed\" for forced motion)");
      continue;
    }
    roles.push_back({role, t->get_string("plugin"), t});
  }
  return roles;
}

std::vector<std::filesystem::path> read_plugin_path(const CaseFile& c) {
  std::vector<std::filesystem::path> path;
  if (c.root.has("plugin_path")) {
    const auto& entry = c.root.entries().at("plugin_path");
    std::vector<std::string> dirs;
    if (const auto* one = std::get_if<std::string>(&entry.value))
      dirs.push_back(*one);
    else
      throw InputError(entry.where, "plugin_path", "expected a string (directories separated by ':')");
    for (const auto& d : dirs) {
      std::size_t start = 0;
      while (start <= d.size()) {
        const auto end = d.find(':', start);
        const std::string part = d.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!part.empty()) {
          std::filesystem::path dir(part);
          path.push_back(dir.is_absolute() ? dir : c.directory() / dir);
        }
        if (end == std::string::npos) break;
        start = end + 1;
      }
    }
  }
  return path;
}

}  // namespace sloshwing
