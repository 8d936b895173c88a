/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: what the pair style hands to the fix and the compute
------------------------------------------------------------------------- */

// The pair style evaluates the SPH sums; fix sph/exlo owns and integrates the per-atom
// state. They meet only through the two plain structures below, which the pair style
// exposes through Pair::extract() ("sph/exlo:materials", "sph/exlo:rates"), so neither
// class includes the other's header.

#ifndef SPH_EXLO_INTERFACE_H
#define SPH_EXLO_INTERFACE_H

#include "sph_exlo_material.h"

#include <vector>

namespace SPHExlo_NS {

// the materials of pair_coeff and which one each atom type uses
struct MaterialTable {
  std::vector<Material> materials;
  std::vector<int> type2material;    // per atom type 1..ntypes: index into materials

  const Material &of_type(int type) const { return materials[type2material[type]]; }
};

// rates of the last force evaluation, per local atom (arrays owned by the pair style)
struct ParticleRates {
  double *drho = nullptr;       // density rate
  double *denergy = nullptr;    // specific internal energy rate
  double **vgrad = nullptr;     // velocity gradient L_ab = dv_a/dx_b, row-major
  double **xsph = nullptr;      // XSPH sum_j m_j/rhobar (v_j - v_i) W_ij
  double *rho_sum = nullptr;    // density by summation; nullptr with continuity
  // what the time step must resolve (see sph_exlo_timestep.h)
  double *sound_speed = nullptr;          // bulk sound speed
  double *viscous_signal = nullptr;       // signal speed of the artificial viscosity
  double *contact_frequency = nullptr;    // bound on contact frequencies; nullptr without contact
  double contact_energy = 0.0;            // this rank's share of the contact potential energy
  double contact_heat = 0.0;              // this rank's share of the heat rate of contact friction
  double *nearest = nullptr;    // distance to the nearest neighbour, from set-up evaluations
};

}    // namespace SPHExlo_NS

#endif
