/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/exlo,FixSPHExlo);
// clang-format on
#else

#ifndef LMP_FIX_SPH_EXLO_H
#define LMP_FIX_SPH_EXLO_H

#include "fix.h"

#include "sph_exlo_guards.h"
#include "sph_exlo_interface.h"
#include "sph_exlo_step_reduction.h"
#include "sph_exlo_threads.h"

#include <memory>
#include <vector>

namespace LAMMPS_NS {

class FixSPHExlo : public Fix {
 public:
  FixSPHExlo(class LAMMPS *, int, char **);
  ~FixSPHExlo() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void reset_dt() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  void *extract(const char *, int &) override;
  void post_run() override;
  void write_data_header(FILE *, int) override;

 protected:
  double **state;
  // what the pair style provides (sph_exlo_interface.h), looked up in init()
  const SPHExlo_NS::MaterialTable *materials;
  const SPHExlo_NS::ParticleRates *rates;
  double h;    // smoothing length of the pair style
  std::unique_ptr<SPHExloGuards> guards;
  bool masses_checked = false;    // at the first set-up of this fix
  // what the restart file said about the mass check of the run that wrote it
  enum { NO_RESTART, RESTART_WITHOUT_MASSES, RESTART_UNCHECKED, RESTART_CHECKED };
  int restart_masses = NO_RESTART;
  // per atom type: 1 if atoms of the type came with a state that is not the reference
  // state of their material (restart, d_sph_* properties): their spacing is deformed
  std::vector<int> evolved_types;
  void check_restart_id();
  bool forward_gradient = false;        // the ghosts need the velocity gradient (pair viscosity)
  bool forward_acceleration = false;    // the ghosts need the acceleration (contact friction)
  bool cfl_warned = false;              // the cfl warning once per fix
  // index of the custom per-atom properties d_sph_rho ... (fix property/atom) that
  // give new atoms their initial state and keep it across write_data, -1 if absent
  int property_index[10];    // one per entry of STATE_PROPERTY_NAMES
  void find_state_properties();

  double cfl;               // Courant factor, 0 = fixed time step
  double dtmin, dtmax;      // floor and ceiling of the adaptive step, 0 = automatic / none
  double dtmin_fraction;    // automatic floor as a fraction of the first adaptive step
  int dt_initialized;       // 1 once the first adaptive step was chosen (restart)
  double xsph_eps;          // XSPH factor epsilon, 0 = off
  int energy_on;            // 0: the energy equation is not integrated
  // integrator pc (default): the predictor-corrector with one force evaluation per step;
  // integrator staggered: kick-drift-kick with the stress, density and energy advanced
  // from the mid-step velocity between two evaluations (see the top of the .cpp file)
  enum { PREDICTOR_CORRECTOR, STAGGERED };
  int integrator = PREDICTOR_CORRECTOR;
  void staggered_stress_update();
  std::vector<double> positions_end;    // x at the end of the step during the mid-step rates
  void correct_state(int i, double inv_m);
  // per atom, the kinetic energy the kicks of this step gave beyond the heating rates of
  // the evaluations (sph_exlo_compatible_energy.h), and this rank's sum since the run
  // started, which the energy watchdog reads
  std::vector<double> kick_energy;
  double integration_energy = 0.0;
  double contact_heat;    // this rank's share of the heat of contact friction (pair
                          // keyword contact); rank 0 holds what a restart file brought
  // the styles whose end of step runs inside this fix's (the walls), found in init()
  std::vector<SPHExlo_NS::StepMember *> step_members;
  // kinetic, internal and contact energy, contact heat and the integration error of
  // the energy, reduced once per output step
  double output_sums[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  bigint output_sums_step = -1;    // the step they were reduced at, -1: stale

  void initialize_new_atoms();
  void capture_rates(int only_missing);
  void check_state(int i, const char *where);
  bool state_finite(int i) const;
  void check_box(int i);
  bool inside_box(int i) const;
  // the per-atom loops of a step on the threads of the rank; the fewest threads any
  // of them ran on in the last step (extract "sph/exlo:atom_threads")
  SPHExlo_NS::AtomLoops atom_loops;
  double atom_threads = 0.0;
  void check_moved_atoms();
  const SPHExlo_NS::Material &material(int type) const { return materials->of_type(type); }
  // the largest signal speed of this rank's atoms (sph_exlo_timestep.h) and its atom
  double local_signal(int &ilimit);
  std::vector<double> signal_work;    // per atom: its signal speed
  double longitudinal_speed_of(int i) const;
  // the atom of the largest signal over all ranks, only for a message (a collective)
  struct LimitingAtom {
    tagint tag = 0;
    double c_long = 0.0, speed = 0.0;
  };
  LimitingAtom limiting_atom();
  double step_of_signal(double courant, double signal) const;
  void apply_dt(double dt);
  // this rank's kinetic, internal and contact energy
  void local_energies(double local[3]) const;
  double local_wall_work() const;
  // the energy terms of the watchdog, reduced here (set-up and end of run) or read from
  // the step's reduction at slot first (kinetic, internal, contact, wall work,
  // integration)
  SPHExloGuards::EnergyTerms energy_terms();
  static SPHExloGuards::EnergyTerms energy_terms(const SPHExlo_NS::StepReduction &, int first);
  double energy_floor();
};

}    // namespace LAMMPS_NS

#endif
#endif
