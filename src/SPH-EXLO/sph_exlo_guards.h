/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: run guards of fix sph/exlo
------------------------------------------------------------------------- */

#ifndef LMP_SPH_EXLO_GUARDS_H
#define LMP_SPH_EXLO_GUARDS_H

#include "pointers.h"

#include "sph_exlo_interface.h"

#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Checks that turn a silently wrong run into an error or a warning: a fixed time step
// above the stable one, a total energy that drifts past a bound, masses that do not
// match the material density and the particle spacing, and commands that change the
// positions behind the back of the SPH state (fix deform). Owned by fix sph/exlo,
// which feeds it what it measures.
class SPHExloGuards : protected Pointers {
 public:
  SPHExloGuards(class LAMMPS *, const std::string &command);

  // cfl_limit C [error|warn] and energy_check tol|off [warn|error] [every N] at
  // arg[iarg]; returns the index of the next keyword, or iarg if arg[iarg] is none
  int settings(int narg, char **arg, int iarg);
  // groupbit of the fix, whether it integrates the internal energy
  void init(int groupbit, bool energy_integrated);
  // masses against rho0 dx^d, with dx the distance of each local atom to its nearest
  // neighbour (ParticleRates::nearest of a set-up evaluation) in the reference
  // configuration. Types with a stored reference (restart) are checked against it;
  // types flagged in evolved (1 per type: atoms read with a deformed state and no
  // reference) are not checked, with a note in the log.
  void check_masses(const SPHExlo_NS::MaterialTable &materials, const double *nearest,
                    const std::vector<int> &evolved);
  // the reference particle volumes as a flat list for the restart record of the fix,
  // and back; unpack returns false if the list does not hold them
  std::vector<double> pack_mass_reference() const;
  bool unpack_mass_reference(const double *list, int n);
  bool has_mass_reference() const { return reference_checked; }
  // the energy terms the watchdog balances: what fix sph/exlo integrates, and the work
  // the material did on moving walls (fix wall/sph/exlo), which left the body
  // integration: the kinetic energy the kicks of the predictor-corrector gave beyond
  // the heating rates of the evaluations since the start of the run
  // (sph_exlo_compatible_energy.h), not part of the balance
  struct EnergyTerms {
    double kinetic = 0.0, internal = 0.0, contact = 0.0, wall_work = 0.0, integration = 0.0;
    double balance() const { return kinetic + internal + contact + wall_work; }
  };
  // the energy at the start of a run, the reference of the energy check, and the
  // smallest energy scale it compares with (1e-6 of sum m c_L^2 / 2)
  void start_run(const EnergyTerms &terms, double floor);
  // the largest Courant number measured stable with the viscosity model of the pair
  // style (sph_exlo_viscosity.h STABLE_CFL); the limit of a fixed step unless cfl_limit
  // was given
  void set_stable_courant(double courant, const std::string &viscosity);
  // a fixed time step dt against the step h / signal at Courant number 1; limiting_atom
  // (a collective) names the atom of that signal, and is called only for a message
  void check_time_step(double dt, double unit_courant_step,
                       const std::function<tagint()> &limiting_atom);
  // the balance of step is checked at the end of the step, in the step's one reduction
  // (fix sph/exlo, after the walls' end of step), and at the end of the run
  bool energy_due(bigint step) const;
  // the largest drift of the run, in the log
  void end_run() const;
  void check_energy(const EnergyTerms &terms, bigint step);

 private:
  std::string cmd;
  double cfl_limit = 0.0;    // largest Courant number dt signal / h of a fixed step, 0: the
                             // stable one of the viscosity model
  double stable_courant = 1.0;
  std::string viscosity_name;
  bool cfl_warn_only = false;
  bool cfl_warned = false;
  // the energy watchdog: by default on, warning above DEFAULT_WARN and stopping above
  // DEFAULT_STOP; energy_check tol sets one bound (error, or warn), off switches it off
  enum { ENERGY_DEFAULT, ENERGY_ERROR, ENERGY_WARN, ENERGY_OFF };
  int energy_mode = ENERGY_DEFAULT;
  double energy_tol = 0.0;
  int energy_every = 10;        // an O(N) sum: 0.1 % of the steps' cost
  bool energy_active = true;    // off by default when a style does unaccounted work
  bool energy_warned = false;
  EnergyTerms energy_start;
  double energy_floor = 0.0;
  double energy_largest = 0.0;
  bigint energy_largest_step = 0;
  double integration_largest = 0.0;    // the integration term, relative as the drift
  bigint integration_largest_step = 0;
  int energy_checks = 0;    // in this run

  // per atom type 0..ntypes: geometric mean of the particle volume (rho0 dx^d or ring
  // volume) and of the spacing in the reference configuration, and the number of atoms
  // they were measured on (0: not measured)
  struct MassReference {
    double log_volume = 0.0;
    double log_dx = 0.0;
    double count = 0.0;
    double on_lattice = 0.0;    // 1: V from an identified lattice, 0: from the spacing alone
  };
  std::vector<MassReference> reference;
  bool reference_checked = false;    // the masses were checked at a set-up
  std::string unaccounted_work(int groupbit, bool energy_integrated) const;
  void report_mass(const SPHExlo_NS::Material &mat, int type, double ratio,
                   const MassReference &ref, bool rings) const;
  double lattice_packing(double dx, std::string &name) const;
};

}    // namespace LAMMPS_NS

#endif
