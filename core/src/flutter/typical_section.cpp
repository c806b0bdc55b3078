#include "flutter/typical_section.hpp"

namespace sloshwing::flutter {

TypicalSection section_of(const SectionParameters& parameters, double elastic_axis) {
  return TypicalSection{linear_section_of(parameters), elastic_axis};
}

StructuralMatrices structural_matrices(const TypicalSection& section) {
  // Row-major arrays, as linear_section.hpp states them.
  const auto matrix = [](const std::array<double, 4>& a) {
    Eigen::Matrix2d m;
    m << a[0], a[1], a[2], a[3];
    return m;
  };
  return {matrix(section.structure.mass), matrix(section.structure.damping), matrix(section.structure.stiffness)};
}

}  // namespace sloshwing::flutter
