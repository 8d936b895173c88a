/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: Coulomb friction as a kinematic stick-slip constraint
------------------------------------------------------------------------- */

// The tangential force of a Coulomb contact in an explicit step, as in the kinematic
// contact of explicit finite-element codes (Hallquist, Goudreau & Benson 1985, CMAME 51,
// 107; Wriggers 2006, Computational Contact Mechanics, 2nd ed., Springer, ch. 5): the
// trial is the force that stops the tangential motion within the step (stick); if it
// lies outside the Coulomb cone |F_t| <= mu F_n it is scaled back onto the cone (slip,
// the return map of the cone), so that a sliding particle feels mu F_n against its
// trial velocity.
//
//   F_t = -m w / dt                if m |w| / dt <= mu F_n      (stick)
//   F_t = -mu F_n w / |w|          otherwise                   (slip)
//
// w is the tangential velocity the particle (or the pair, with the reduced mass m)
// would have at the end of the step without friction; F_n <= 0 (no compression) gives
// no friction. Used by fix wall/sph/exlo and by the contact between bodies.

#ifndef SPH_EXLO_FRICTION_H
#define SPH_EXLO_FRICTION_H

#include <cmath>

namespace SPHExlo_NS {

// F (3 components) from the trial velocity w (3 components, tangential); returns true
// when the contact sticks
inline bool coulomb_force(double mu, double fn, double m, double dt, const double *w, double *F)
{
  const double wnorm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double stick = m * wnorm / dt;
  const double bound = fn > 0.0 ? mu * fn : 0.0;
  if (stick <= bound) {
    for (int k = 0; k < 3; k++) F[k] = -m * w[k] / dt;
    return true;
  }
  const double scale = bound / wnorm;    // wnorm > 0 here: stick > bound >= 0
  for (int k = 0; k < 3; k++) F[k] = -scale * w[k];
  return false;
}

}    // namespace SPHExlo_NS

#endif
