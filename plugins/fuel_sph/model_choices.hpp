#pragma once
// The choices a case makes among the solver's models, apart from the solver, so that the keys
// that name them (fuel_sph_keys.hpp) and the solver that uses them share one definition.

namespace sloshwing::fuel_sph {

// Where a wall particle's pressure comes from: its own density, integrating the continuity
// equation like the fluid's (dynamic, Crespo et al. 2007), or the fluid next to it (extrapolated,
// wall_pressure.hpp, which says what each costs).
enum class WallModel { dynamic, extrapolated };

// The time integrator: the paper's Newmark-beta with fixed-point passes, or kick-drift-kick.
enum class Scheme { newmark, symplectic };

// The load a coupled step hands on: the wall load after its last substep (the paper's); the mean
// over its substeps' ends, which stands for the step's middle and so lags by half a step; or that
// mean carried on to the step's end along the change from the previous step's mean.
enum class LoadSampling { last_substep, step_average, step_centred };

}  // namespace sloshwing::fuel_sph
