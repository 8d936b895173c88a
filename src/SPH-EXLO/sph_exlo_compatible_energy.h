/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the internal energy of a step from the work its kicks did
------------------------------------------------------------------------- */

// The pair style returns, with the forces f of an evaluation, the heating rate h(f, u)
// that belongs to them at the velocity u of that evaluation. It is linear in u at fixed
// f, and sum_i m_i h_i(f, u) = -sum_i f_i . u_i: the two sides of every SPH pair (real
// or wall image) share its work. A kick that changes v by dt_k a (a = f/m) changes
// the kinetic energy by m a . u_mean dt_k, the work at the kick's mean velocity u_mean.
// The internal energy therefore takes the heating at that velocity,
//   h(f, u_mean) = h(f, u_eval) - a . (u_mean - u_eval),
// the difference given to the particle that is kicked, and the total energy changes
// by round-off only (Owen 2014, Int. J. Numer. Meth. Fluids 75, 749, splits the same
// difference pairwise). Both integrators of fix sph/exlo apply two accelerations a
// step, the last evaluation's and the new one:
//   predictor-corrector  v1 = v0 + dt/2 (a0 + a1): both kicks at u_mean = (v0 + v1)/2;
//                        a1's rate is given at the predicted velocity v0 + dt a0
//   staggered            v' = v0 + dt/2 a0, v1 = v' + dt/2 a1: u_mean (v0 + v')/2 and
//                        (v' + v1)/2; a1's rate is given at v'
//   e1 = e0 + dt/2 (h(f0, u_mean,0) + h(f1, u_mean,1)),
// and the rate kept for the next step is h(f1, v1), at the velocity that step starts
// from. Taking the rates at the evaluation velocities instead left out
// m dt^2/8 |a1 - a0|^2 per particle and step in the predictor-corrector, energy that
// the kicks gave and no heating took: +2 % in 20 000 steps of a smooth elastic flow
// with the limited viscosity (doc/src/extremes.rst, "Energy of an undamped elastic
// flow"). That quantity is still tallied: it grows without bound when the
// predictor-corrector amplifies a mode that no viscosity damps, and the energy
// watchdog reads it.

#ifndef SPH_EXLO_COMPATIBLE_ENERGY_H
#define SPH_EXLO_COMPATIBLE_ENERGY_H

namespace SPHExlo_NS {

// the heating rate of an evaluation's forces (acceleration a) at the velocity u, from
// the rate it gave at u_eval
inline double heating_at(double rate, const double *a, const double *u, const double *u_eval,
                         int dim)
{
  double shift = 0.0;
  for (int k = 0; k < dim; k++) shift += a[k] * (u[k] - u_eval[k]);
  return rate - shift;
}

}    // namespace SPHExlo_NS

#endif
