#include "flutter/flutter_case_reader.hpp"

#include <sloshwing/toolkit/section_parameters.hpp>

namespace sloshwing::flutter {

FlutterProblem read_flutter_problem(const CaseFile& c) {
  const Params* structure = c.table("structure");
  if (!structure)
    throw InputError(SourceLocation{c.path.string(), 0}, "[structure]",
                     "required table is missing: sloshwing flutter reads the pitch_plunge section from it");
  const Params& p = *structure;
  const std::string plugin = p.get_string("plugin");
  if (plugin != "pitch_plunge")
    throw p.error("plugin", "sloshwing flutter analyses the pitch_plunge section, not '" + plugin + "'");

  FlutterProblem problem;
  TypicalSection& s = problem.section;
  // The keys and bounds of the pitch_plunge plugin, read by the same SDK function.
  const SectionParameters q = read_section_parameters(p);
  s.mass_ratio = q.mass_ratio;
  s.static_imbalance = q.static_imbalance;
  s.radius_of_gyration_sq = q.radius_of_gyration_sq;
  s.frequency_ratio = q.frequency_ratio;
  s.fuel_mass_factor = q.fuel_mass_factor;
  s.damping_ratio_h = q.damping_ratio_h;
  s.damping_ratio_alpha = q.damping_ratio_alpha;

  const Params* reference = c.table("reference");
  if (!reference || !reference->has("elastic_axis"))
    throw InputError(reference ? reference->where() : SourceLocation{c.path.string(), 0}, "[reference] elastic_axis",
                     "required by sloshwing flutter but not given");
  s.elastic_axis = reference->get_number("elastic_axis");
  // Prandtl-Glauert's 1/beta has no meaning at and above Mach 1.
  problem.mach = reference->get_number("mach", 0.0, Bounds{0.0, 1.0, false, true});
  return problem;
}

}  // namespace sloshwing::flutter
