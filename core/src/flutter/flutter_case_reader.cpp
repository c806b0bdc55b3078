#include "flutter/flutter_case_reader.hpp"

#include "run/scene.hpp"

namespace sloshwing::flutter {

FlutterProblem read_flutter_problem(CaseFile c, const std::vector<std::filesystem::path>& plugin_path) {
  FlutterProblem problem;
  const Params* reference = c.table("reference");
  if (!reference || !reference->has("elastic_axis"))
    throw InputError(reference ? reference->where() : SourceLocation{c.path.string(), 0}, "[reference] elastic_axis",
                     "required by sloshwing flutter but not given");
  problem.section.elastic_axis = reference->get_number("elastic_axis");
  // Prandtl-Glauert's 1/beta has no meaning at and above Mach 1.
  problem.mach = reference->get_number("mach", problem.mach, Bounds{0.0, 1.0, false, true});
  // The analysis is non-dimensional: a Mach number needs no speed of sound, but the shared reader
  // of [reference] (and a structure given speed_index) derives the speed from one.
  if (reference->has("mach") && !reference->has("sound_speed")) {
    const SourceLocation where{"<sloshwing flutter: any speed of sound>", 0};
    c.root.table_for_update("reference", where).set("sound_speed", 340.0, where);
  }

  const auto scene = load_structure(std::move(c), plugin_path);
  const LoadedPlugin& structure = scene->plugins.front();
  try {
    problem.section.structure = scene->structure()->linear_section();
  } catch (const NotProvided&) {
    const Params& table = *scene->settings.roles.front().table;
    throw InputError(
        table.where("plugin"), "[structure] plugin",
        "sloshwing flutter analyses a structure that states its equations as a linear pitch-plunge section "
        "(Structure::linear_section, as pitch_plunge does); " +
            structure.who() + " does not");
  } catch (const std::exception& e) { throw PluginError(structure.who() + " failed in linear_section: " + e.what()); }
  return problem;
}

}  // namespace sloshwing::flutter
