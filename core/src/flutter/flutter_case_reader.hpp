#pragma once
// The section `sloshwing flutter` analyses: the case's structure plugin, configured from its
// [structure] table as a run would configure it, states its linear equations
// (Structure::linear_section); [reference] elastic_axis places Theodorsen's loads and [reference]
// mach is the Mach number. A case that runs in the time domain therefore gives the same section
// here and a bad value gives the same file/line/key error.
#include "case/case_file.hpp"
#include "flutter/typical_section.hpp"

#include <filesystem>
#include <vector>

namespace sloshwing::flutter {

struct FlutterProblem {
  TypicalSection section;
  double mach = 0;  // [reference] mach, 0 when not given
};

// Throws InputError naming the file (or command-line option), line and key of a bad value, also
// for a structure plugin that does not state a linear section.
FlutterProblem read_flutter_problem(CaseFile case_file, const std::vector<std::filesystem::path>& plugin_path);

}  // namespace sloshwing::flutter
