/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: run guards of fix sph/exlo
------------------------------------------------------------------------- */

#ifndef LMP_SPH_EXLO_GUARDS_H
#define LMP_SPH_EXLO_GUARDS_H

#include "pointers.h"

#include "sph_exlo_interface.h"

#include <string>

namespace LAMMPS_NS {

// Checks that turn a silently wrong run into an error or a warning: a fixed time step
// above the stable one, a total energy that drifts past a bound, masses that do not
// match the material density and the particle spacing, and commands that change the
// positions behind the back of the SPH state (fix deform). Owned by fix sph/exlo,
// which feeds it what it measures.
class SPHExloGuards : protected Pointers {
 public:
  SPHExloGuards(class LAMMPS *, const std::string &command);

  // cfl_limit C [error|warn] and energy_check tol [every N] at arg[iarg]; returns the
  // index of the next keyword, or iarg if arg[iarg] is none of them
  int settings(int narg, char **arg, int iarg);
  void init();
  // masses against rho0 dx^d, with dx the distance of each local atom to its nearest
  // neighbour (ParticleRates::nearest of a set-up evaluation)
  void check_masses(const SPHExlo_NS::MaterialTable &materials, const double *nearest);
  // the total energy at the start of a run, the reference of the energy check
  void start_run(double total_energy);
  // a fixed time step dt against the stable step h / signal of atom tag (Courant 1)
  void check_time_step(double dt, double stable, tagint tag);
  bool energy_due() const;
  void check_energy(double total_energy);

 private:
  std::string cmd;
  double cfl_limit = 1.0;    // largest Courant number dt signal / h of a fixed step
  bool cfl_warn_only = false;
  bool cfl_warned = false;
  double energy_tol = 0.0;   // 0: no energy check
  int energy_every = 100;
  double energy_start = 0.0;

};

}    // namespace LAMMPS_NS

#endif
