#pragma once
// The plugin's keys, read and checked: everything the solver needs from the case file.
#include "particle_layout.hpp"
#include "sph_solver.hpp"
#include "tank_geometry.hpp"

#include <sloshwing/context.hpp>
#include <sloshwing/params.hpp>
#include <sloshwing/toolkit/fuel_tank.hpp>

#include <string>
#include <vector>

namespace sloshwing::fuel_sph {

struct SphConfiguration {
  SolverSettings settings;
  TankGeometry tank;
  FillSpec fill;
  double h_factor = 2;
  double fill_fraction = 0;            // liquid depth / tank height at rest
  std::vector<Point> pressure_probes;  // body frame, inside the tank
  std::vector<double> level_probes;    // body-frame abscissae within the tank's width
  std::vector<std::string> warnings;   // for the run log
  // The loads handed on are the solver's times load_scale, whole or their sloshing part only.
  double load_scale = 1;
  bool scale_sloshing_only = false;
};

// Throws InputError (via Params::error) naming the key for anything missing, out of range or
// inconsistent.
SphConfiguration read_configuration(const Params& p, const Context& ctx);

}  // namespace sloshwing::fuel_sph
