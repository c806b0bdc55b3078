#include "flutter/flutter_command.hpp"

#include "case/case_file.hpp"
#include "flutter/flutter_case_reader.hpp"
#include "flutter/flutter_csv.hpp"
#include "flutter/flutter_plot.hpp"
#include "flutter/flutter_point.hpp"
#include "flutter/static_divergence.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace sloshwing::flutter {
namespace {

namespace fs = std::filesystem;

const SourceLocation command_line{"<command line>", 0};

struct SectionOption {
  const std::optional<double>& value;
  const char* option;
  const char* table;
  const char* key;
};

std::vector<SectionOption> section_options(const FlutterOptions& o) {
  return {{o.mass_ratio, "--mass-ratio", "structure", "mass_ratio"},
          {o.static_imbalance, "--xa", "structure", "static_imbalance"},
          {o.radius_of_gyration_sq, "--ra2", "structure", "radius_of_gyration_sq"},
          {o.frequency_ratio, "--sigma", "structure", "frequency_ratio"},
          {o.elastic_axis, "--a", "reference", "elastic_axis"},
          {o.mach, "--mach", "reference", "mach"}};
}

// The case (or an empty pitch_plunge section) with --set and the section options written into its
// tables, each value remembering the option it came from for error messages.
CaseFile flutter_case(const FlutterOptions& o) {
  // Without a case, unit scales: the non-dimensional analysis does not depend on them, but the
  // pitch_plunge plugin needs a semichord, a density and a frequency to be configured.
  CaseFile c = o.case_path ? read_case_file(*o.case_path)
                           : parse_case_text(
                                 "[reference]\nsemichord = 1.0\ndensity = 1.0\n"
                                 "[structure]\nplugin = \"pitch_plunge\"\nomega_alpha = 1.0\n",
                                 command_line.file);
  for (const auto& assignment : o.overrides) apply_override(c, assignment);
  for (const SectionOption& s : section_options(o)) {
    if (s.value) {
      const SourceLocation where{s.option, 0};
      c.root.table_for_update(s.table, where).set(s.key, *s.value, where);
    } else if (!o.case_path && std::string(s.option) != "--mach") {
      throw InputError(command_line, s.option, "required without a case file");
    }
  }
  return c;
}

AeroOptions aero_options(const FlutterOptions& o, double mach) {
  AeroOptions aero;
  aero.theodorsen = o.theodorsen == "jones" ? TheodorsenModel::jones : TheodorsenModel::exact;
  aero.mach = mach;
  const std::string compressibility = o.compressibility.value_or(mach > 0 ? "prandtl_glauert" : "none");
  aero.compressibility =
      compressibility == "prandtl_glauert" ? Compressibility::prandtl_glauert : Compressibility::none;
  if (mach > 0 && aero.compressibility == Compressibility::none)
    spdlog::warn("Mach {} is not used: --compressibility none gives incompressible loads", mach);
  return aero;
}

std::vector<double> sweep_speeds(const FlutterOptions& o, const TypicalSection& section) {
  const double v_max = o.v_max.value_or(default_speeds(section).back());  // --v-max widens it
  if (!(o.v_min >= 0) || !std::isfinite(o.v_min)) throw InputError(command_line, "--v-min", "must be >= 0");
  if (!(v_max > o.v_min) || !std::isfinite(v_max)) throw InputError(command_line, "--v-max", "must exceed --v-min");
  if (o.points < 2 || o.points > 1000000) throw InputError(command_line, "--points", "must be in [2, 1000000]");
  return speed_range(o.v_min, v_max, o.points);
}

fs::path csv_path(const FlutterOptions& o) {
  if (o.csv) return *o.csv;
  const fs::path dir = o.out_dir     ? fs::path(*o.out_dir)
                       : o.case_path ? fs::path("output") / fs::path(*o.case_path).stem()
                                     : fs::path("output") / "flutter";
  return dir / "flutter.csv";
}

void print_problem(const TypicalSection& s, const AeroOptions& aero, const std::vector<double>& speeds) {
  const LinearSection& q = s.structure;
  std::printf("section: mu %g, a %g, aerodynamic force factor f_s %g\n", q.mass_ratio, s.elastic_axis,
              q.aero_force_factor);
  std::printf("  M = [%g %g; %g %g], C = [%g %g; %g %g], K = [%g %g; %g %g]  (q = (h/b, alpha), tau = w_a t)\n",
              q.mass[0], q.mass[1], q.mass[2], q.mass[3], q.damping[0], q.damping[1], q.damping[2], q.damping[3],
              q.stiffness[0], q.stiffness[1], q.stiffness[2], q.stiffness[3]);
  if (aero.compressibility == Compressibility::prandtl_glauert)
    std::printf("aerodynamics: Theodorsen (%s), Prandtl-Glauert at Mach %g\n", theodorsen_model_name(aero.theodorsen),
                aero.mach);
  else
    std::printf("aerodynamics: Theodorsen (%s), incompressible\n", theodorsen_model_name(aero.theodorsen));
  std::printf("p-k sweep: V = U/(b w_a) from %g to %g, %zu speeds\n", speeds.front(), speeds.back(), speeds.size());
}

void print_flutter(const std::optional<FlutterPoint>& point, const PkResult& sweep, const TypicalSection& section) {
  if (!point) {
    std::printf("no flutter for V = U/(b w_a) in [%g, %g]: no mode's damping ratio goes from positive to negative\n",
                sweep.speeds.front(), sweep.speeds.back());
    return;
  }
  const ModeRoots wind_off = wind_off_modes(section);
  const bool divergence = point->frequency_ratio < 1e-6;
  std::printf("%s of mode %d (the one starting at w/w_a = %.6g):\n", divergence ? "static divergence" : "flutter",
              point->mode + 1, wind_off[point->mode].frequency_ratio());
  std::printf("  flutter speed index V = U/(b w_a)  = %.6f\n", point->speed_index);
  std::printf("  V_f = V/sqrt(mu)                   = %.6f\n", point->flutter_speed_index);
  std::printf("  frequency ratio w/w_a              = %.6f\n", point->frequency_ratio);
  std::printf("  reduced frequency k = w b/U        = %.6f\n", point->reduced_frequency);
}

void print_divergence(const TypicalSection& section, const AeroOptions& aero) {
  if (const auto v = divergence_speed_index(section, aero))
    std::printf("static divergence at V = %.6f (V_f = %.6f)\n", *v, *v / std::sqrt(section.mass_ratio()));
  else
    std::printf("no static divergence: the elastic axis is at or ahead of the quarter chord\n");
}

}  // namespace

void run_flutter(const FlutterOptions& o) {
  const FlutterProblem problem = read_flutter_problem(flutter_case(o), o.plugin_path);
  const TypicalSection& section = problem.section;
  const AeroOptions aero = aero_options(o, problem.mach);
  const std::vector<double> speeds = sweep_speeds(o, section);
  print_problem(section, aero, speeds);

  const PkResult sweep = solve_pk(section, aero, speeds);
  for (std::size_t i = 0; i < speeds.size(); ++i)
    for (int m = 0; m < mode_count; ++m)
      if (!sweep.roots[i][m].converged)
        spdlog::warn("the k iteration of mode {} at V = {} did not converge; its row is the last iterate", m + 1,
                     speeds[i]);
  const auto point = find_flutter(section, aero, sweep);
  print_flutter(point, sweep, section);
  print_divergence(section, aero);

  const fs::path csv = csv_path(o);
  write_flutter_csv(csv, sweep, section.mass_ratio(), o.csv ? "--csv" : "--out");
  std::printf("wrote %s\n", csv.string().c_str());
  if (o.plot)
    if (const auto png = plot_flutter(csv, point)) std::printf("wrote %s\n", png->string().c_str());
}

}  // namespace sloshwing::flutter
