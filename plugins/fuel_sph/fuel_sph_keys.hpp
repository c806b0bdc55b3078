#pragma once
// The keys of the fuel_sph plugin, declared once (sloshwing/keys.hpp). The tank, its fill and the
// fuel's density are every fuel plugin's (toolkit/fuel_tank.hpp, in [fuel]); these are this
// model's own, in [fuel.fuel_sph] (Params::model_table), and each has a default.
#include <sloshwing/keys.hpp>
#include <sloshwing/toolkit/fuel_tank.hpp>

#include "model_choices.hpp"

namespace sloshwing::fuel_sph::keys {

inline const char* const model = "fuel_sph";  // the sub-table [fuel.fuel_sph]
// Each key below joins this list as it is declared (sloshwing/keys.hpp), named in the sub-table.
inline KeyDeclarations declared{model};

inline const NumberKey dx = declared.add(NumberKey{.name = "dx",
                                                   .unit = "m",
                                                   .doc = "lattice spacing of the particles",
                                                   .bounds = Bounds::positive(),
                                                   .default_text = "or particles_across"});
inline const IntegerKey particles_across = declared.add(IntegerKey{
    .name = "particles_across", .doc = "particles across the tank's width", .lo = 3, .hi = 100000, .fallback = 40});
inline const NumberKey h_factor = declared.add(NumberKey{
    .name = "h_factor", .doc = "smoothing length over dx", .bounds = Bounds::closed(1.0, 3.0), .fallback = 2.0});
inline const NumberKey initial_wave_amplitude =
    declared.add(NumberKey{.name = "initial_wave_amplitude",
                           .unit = "m",
                           .doc = "first-mode tilt of a level fill, a cos(pi (x - x_min) / width)",
                           .fallback = 0.0});
inline const EnumKey<bool> initial_surface = declared.add(EnumKey<bool>{
    .name = "initial_surface",
    .doc = "a level fill at t = 0: level under gravity at the initial pose, or parallel to the tank floor",
    .choices = {{"level", true}, {"tank", false}},
    .fallback = true});
inline const NumberKey max_speed =
    declared.add(NumberKey{.name = "max_speed",
                           .unit = "m/s",
                           .doc = "largest fluid speed expected besides free fall over the tank height",
                           .bounds = Bounds::non_negative(),
                           .fallback = 0.0});
inline const NumberKey sound_speed = declared.add(NumberKey{.name = "sound_speed",
                                                            .unit = "m/s",
                                                            .doc = "artificial sound speed c0",
                                                            .bounds = Bounds::positive(),
                                                            .default_text = "10 (sqrt(2 g H) + max_speed)"});
inline const NumberKey viscosity = declared.add(NumberKey{.name = "viscosity",
                                                          .unit = "m^2/s",
                                                          .doc = "kinematic viscosity in Morris's term",
                                                          .bounds = Bounds::non_negative(),
                                                          .fallback = 1e-6});
inline const NumberKey delta_sph = declared.add(NumberKey{.name = "delta_sph",
                                                          .doc = "density diffusion coefficient (0.1 is usual)",
                                                          .bounds = Bounds::closed(0, 1),
                                                          .fallback = 0.0});
inline const EnumKey<WallModel> walls = declared.add(
    EnumKey<WallModel>{.name = "walls",
                       .doc = "wall-particle pressure from their own density, or extrapolated from the fluid",
                       .choices = {{"dynamic", WallModel::dynamic}, {"extrapolated", WallModel::extrapolated}},
                       .fallback = WallModel::dynamic});
inline const EnumKey<Scheme> integrator =
    declared.add(EnumKey<Scheme>{.name = "integrator",
                                 .doc = "the paper's Newmark-beta with fixed-point passes, or kick-drift-kick",
                                 .choices = {{"newmark", Scheme::newmark}, {"symplectic", Scheme::symplectic}},
                                 .fallback = Scheme::newmark});
inline const NumberKey courant =
    declared.add(NumberKey{.name = "courant",
                           .doc = "substep dt = courant min(h / (c + |v|max), sqrt(h / |a|max))",
                           .bounds = Bounds{0, 1, false, true},
                           .fallback = 0.25});
inline const EnumKey<LoadSampling> loads = declared.add(EnumKey<LoadSampling>{
    .name = "loads",
    .doc = "the loads a coupled step hands on: the mean over the step's substeps carried to the step's end by the "
           "change from the previous step's, the last substep's (the paper's, which samples the fuel's ringing and "
           "damps the structure), or the mean alone (half a step late)",
    .choices = {{"step_centred", LoadSampling::step_centred},
                {"last_substep", LoadSampling::last_substep},
                {"step_average", LoadSampling::step_average}},
    // Not the paper's sampling: its point sample of the ringing takes energy from the section as a
    // damping ratio of 0.05-0.09 would (docs/study/attractor.md, "The fuel's lag under forced pitch").
    .fallback = LoadSampling::step_centred});
inline const EnumKey<bool> substep_motion = declared.add(EnumKey<bool>{
    .name = "substep_motion",
    .doc = "the tank's path over a coupled step's substeps: the pose interpolated linearly between the step's ends, "
           "or cubic Hermite in pose and rate, without a kink at each step's end (toolkit/smooth_substep_motion.hpp)",
    .choices = {{"linear", false}, {"hermite", true}},
    .fallback = false});
inline const NumberKey load_scale =
    declared.add(NumberKey{.name = "load_scale",
                           .doc = "the loads handed on, times this: 1 is physical; mu (60 for Isogai's section) is "
                                  "the scaling of the paper's printed S_f (docs/fuelled-scenes.md, About S_f)",
                           .bounds = Bounds::closed(0, 1000),
                           .fallback = 1.0});
inline const EnumKey<bool> load_scale_part =
    declared.add(EnumKey<bool>{.name = "load_scale_part",
                               .doc = "what load_scale multiplies: the load less the fuel's weight (which the "
                                      "structure balances), or its sloshing part (the load less the rigid fuel's)",
                               .choices = {{"dynamic", false}, {"sloshing", true}},
                               .fallback = false});
inline const NumberKey neighbour_skin =
    declared.add(NumberKey{.name = "neighbour_skin",
                           .doc = "> 0: the pairs within 2h + neighbour_skin h kept over substeps and summed "
                                  "once per pair (dynamic walls); 0: a new neighbour search every evaluation",
                           .bounds = Bounds::closed(0, 1),
                           .fallback = 0.0});
inline const NumberKey newmark_tolerance = declared.add(NumberKey{.name = "newmark_tolerance",
                                                                  .doc = "change per pass, relative to dx and rho0",
                                                                  .bounds = Bounds{0, 1e-2, true, false},
                                                                  .fallback = 1e-8});
inline const IntegerKey newmark_max_iterations = declared.add(IntegerKey{
    .name = "newmark_max_iterations", .doc = "fixed-point passes per substep", .lo = 1, .hi = 1000, .fallback = 20});
inline const EnumKey<bool> on_unconverged =
    declared.add(EnumKey<bool>{.name = "on_unconverged",
                               .doc = "a substep at newmark_max_iterations: warn and count it, or stop the run",
                               .choices = {{"warn", false}, {"error", true}},
                               .fallback = false});
inline const NumberKey density_min_ratio = declared.add(NumberKey{.name = "density_min_ratio",
                                                                  .doc = "the run stops below this density / rho0",
                                                                  .bounds = Bounds::open(0, 1),
                                                                  .fallback = 0.5});
inline const NumberKey density_max_ratio = declared.add(NumberKey{.name = "density_max_ratio",
                                                                  .doc = "the run stops above this density / rho0",
                                                                  .bounds = Bounds{1, 100, true, false},
                                                                  .fallback = 2.0});
inline const NumberKey sloshing_speed =
    declared.add(NumberKey{.name = "sloshing_speed",
                           .unit = "m/s",
                           .doc = "speed above which a particle counts in the sloshing mass",
                           .bounds = Bounds::positive(),
                           .default_text = "c0 / 1000"});
inline const RowsKey pressure_probes =
    declared.add(RowsKey{.name = "pressure_probes",
                         .unit = "m",
                         .doc = "points [[x, y], ...] in the tank: scalars pressure_probe_1, ...",
                         .columns = 2,
                         .default_text = "none"});
inline const VectorKey level_probes =
    declared.add(VectorKey{.name = "level_probes",
                           .unit = "m",
                           .doc = "abscissae [x, ...]: free-surface height scalars level_probe_1, ...",
                           .default_text = "none"});

}  // namespace sloshwing::fuel_sph::keys
