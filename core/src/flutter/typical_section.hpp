#pragma once
// The section `sloshwing flutter` analyses: the structure's linear equations as its plugin states
// them (Structure::linear_section, sloshwing/linear_section.hpp) and the elastic axis, which places
// Theodorsen's loads on the chord.
#include <sloshwing/linear_section.hpp>
#include <sloshwing/toolkit/typical_section.hpp>

#include <Eigen/Core>

namespace sloshwing::flutter {

struct TypicalSection {
  LinearSection structure;
  double elastic_axis = -2.0;  // a, semichords aft of mid-chord

  double mass_ratio() const { return structure.mass_ratio; }
};

// Isogai's parameters as the pitch_plunge plugin reads them (f_s by hand), on an elastic axis a.
TypicalSection section_of(const SectionParameters& parameters, double elastic_axis);

struct StructuralMatrices {
  Eigen::Matrix2d mass, damping, stiffness;
};

StructuralMatrices structural_matrices(const TypicalSection& section);

}  // namespace sloshwing::flutter
