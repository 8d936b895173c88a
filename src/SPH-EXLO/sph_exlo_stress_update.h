/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the stress update of one particle

   Everything that turns a particle's density, energy and velocity gradient into its
   stress, on one row of the per-atom state (sph_exlo_state.h), for the material of the
   particle: the EOS with the damage pressure clip, the Jaumann-rate Hooke law, the
   return map of the strength model (perfect plasticity, Johnson-Cook) and failure.
   fix sph/exlo calls it at the predictor and the corrector of its integrator (and
   at the mid-step stress update of integrator staggered) and nowhere else; the pair style and compute sph/exlo/atom read what it stored.
------------------------------------------------------------------------- */

#ifndef SPH_EXLO_STRESS_UPDATE_H
#define SPH_EXLO_STRESS_UPDATE_H

#include "sph_exlo_material.h"    // Material: EOS, strength and failure of a particle

namespace SPHExlo_NS {
namespace StressUpdate {

  // pressure and sound speed of the material at density rho and energy e; failed
  // material carries no tension
  void pressure_and_sound_speed(const Material &mat, double rho, double e, bool failed, double &p,
                                double &c);

  // the same at the stored density and energy, stored in the row
  void equation_of_state(const Material &mat, double *s);

  // deviatoric stress rate of the Jaumann-rate Hooke law at the stored deviator for the
  // velocity gradient L (row-major 3x3); zero for a material without strength
  void deviator_rate(const Material &mat, const double *s, const double *L, double *dS);

  // predictor: the deviator advanced by dt with the stored rate and mapped back onto
  // the yield surface (the plastic strain is taken at the corrector)
  void predict(const Material &mat, double *s, double dt);

  // corrector: the deviator from the start of the step with the mean of the stored and
  // the new rate dS_new, mapped back with the plastic strain counted, then failure
  // and the equation of state at the corrected density and energy
  void correct(const Material &mat, double *s, const double *dS_new, double half_dt);

  // equivalent strain rate sqrt(2/3 d':d') of a velocity gradient, row-major
  double equivalent_strain_rate(const double *L);

}    // namespace StressUpdate
}    // namespace SPHExlo_NS

#endif
