/* ----------------------------------------------------------------------
   SPH-EXLO: the stress update of one particle
------------------------------------------------------------------------- */

#include "sph_exlo_stress_update.h"

#include "sph_exlo_state.h"
#include "sph_exlo_tensor.h"

#include <cmath>

namespace SPHExlo_NS {
namespace StressUpdate {

  namespace {
    // what a flow stress may depend on, from a row of the state
    PlasticState plastic_state(const double *s)
    {
      PlasticState st;
      st.epsp = s[State::EPSP];
      st.strain_rate = s[State::STRAIN_RATE];
      st.energy = s[State::ENERGY];
      return st;
    }
  }    // namespace

  void pressure_and_sound_speed(const Material &mat, double rho, double e, bool failed, double &p,
                                double &c)
  {
    p = mat.eos->pressure(rho, e);
    if (failed && p < 0.0) p = 0.0;
    c = std::sqrt(mat.eos->sound_speed_sq(rho, e));
  }

  void equation_of_state(const Material &mat, double *s)
  {
    pressure_and_sound_speed(mat, s[State::RHO], s[State::ENERGY], s[State::DAMAGE] != 0.0,
                             s[State::PRESSURE], s[State::SOUND_SPEED]);
  }

  void deviator_rate(const Material &mat, const double *s, const double *L, double *dS)
  {
    if (!mat.strength->has_deviator()) {
      for (int k = 0; k < 6; k++) dS[k] = 0.0;
      return;
    }
    double Lm[3][3];
    for (int k = 0; k < 9; k++) Lm[k / 3][k % 3] = L[k];
    jaumann_deviator_rate(&s[State::S], Lm, mat.strength->shear_modulus(), dS);
  }

  void predict(const Material &mat, double *s, double dt)
  {
    const StrengthModel &strength = *mat.strength;
    if (!strength.has_deviator() || s[State::DAMAGE] != 0.0) return;
    for (int k = 0; k < 6; k++) s[State::S + k] += dt * s[State::DS + k];
    strength.return_map(&s[State::S], plastic_state(s));
  }

  void correct(const Material &mat, double *s, const double *dS_new, double half_dt)
  {
    const StrengthModel &strength = *mat.strength;
    if (strength.has_deviator()) {
      for (int k = 0; k < 6; k++) {
        s[State::S + k] = s[State::S_START + k] + half_dt * (s[State::DS + k] + dS_new[k]);
        s[State::DS + k] = dS_new[k];
      }
      s[State::EPSP] += strength.return_map(&s[State::S], plastic_state(s));
    }
    // irreversible failure: once the criterion is met the particle keeps no
    // deviatoric stress, and the EOS below clips its pressure at zero
    if (s[State::DAMAGE] == 0.0 && mat.failure->active()) {
      const double p = mat.eos->pressure(s[State::RHO], s[State::ENERGY]);
      if (mat.failure->fails(p, &s[State::S], s[State::EPSP])) s[State::DAMAGE] = 1.0;
    }
    if (s[State::DAMAGE] != 0.0)
      for (int k = 0; k < 6; k++) s[State::S + k] = s[State::DS + k] = 0.0;
    equation_of_state(mat, s);
  }

  double equivalent_strain_rate(const double *L)
  {
    double Lm[3][3], d[6];
    for (int k = 0; k < 9; k++) Lm[k / 3][k % 3] = L[k];
    strain_rate(Lm, d);
    const double third = (d[XX] + d[YY] + d[ZZ]) / 3.0;
    d[XX] -= third;
    d[YY] -= third;
    d[ZZ] -= third;
    return std::sqrt(2.0 / 3.0 * contract(d, d));
  }

}    // namespace StressUpdate
}    // namespace SPHExlo_NS
