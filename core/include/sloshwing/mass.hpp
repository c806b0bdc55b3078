#pragma once
// Mass properties of a body part per unit span, in body coordinates (metres from the reference
// point, the frame that equals the inertial one when the motion is zero). A fuel plugin reports
// those of its fuel at rest, so that a structure can hold the totals of wing plus fuel fixed (the
// paper's section 5.3.1) and balance the fuel's weight.
#include <cmath>

namespace sloshwing {

struct MassProperties {
  double mass = 0;      // [kg/m]
  double x = 0, y = 0;  // centre of mass, body coordinates [m]
  double inertia = 0;   // moment of inertia about the reference point [kg m^2/m]
  double density = 0;   // of the material (a fuel's liquid density) [kg/m^3]; 0 if not known

  // Moment of inertia about the centre of mass.
  bool known() const { return std::isfinite(mass) && mass > 0; }
  double inertia_about_centre() const { return inertia - mass * (x * x + y * y); }
};

}  // namespace sloshwing
