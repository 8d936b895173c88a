/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the signal speed of the adaptive time step
------------------------------------------------------------------------- */

// dt = cfl h / max_i signal_i (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, 543) with
//   signal_i = c_L,i + |v_i| + (viscous signal speed, where i is compressed)
// and c_L = sqrt(c^2 + 4G/(3 rho)) the longitudinal elastic speed, so that the elastic
// precursor is resolved. A contact spring of frequency omega acts as a signal speed
// h omega (dt <= cfl/omega). This is the one place the formula is written, for every
// geometry: the pair style supplies c, the viscous term and omega (ParticleRates).

#ifndef SPH_EXLO_TIMESTEP_H
#define SPH_EXLO_TIMESTEP_H

#include <cmath>

namespace SPHExlo_NS {

inline double longitudinal_speed(double c, double shear_modulus, double rho)
{
  return std::sqrt(c * c + 4.0 * shear_modulus / (3.0 * rho));
}

inline double signal_speed(double c_long, double speed, double viscous, double h_omega)
{
  const double signal = c_long + speed + viscous;
  return h_omega > signal ? h_omega : signal;
}

}    // namespace SPHExlo_NS

#endif
