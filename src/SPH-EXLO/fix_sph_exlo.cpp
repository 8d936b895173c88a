/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// fix sph/exlo owns the per-atom SPH state and integrates it with a second-order
// predictor-corrector (one force evaluation per step):
//   predict   x  += dt v + dt^2/2 a,   v* = v + dt a,   q* = q + dt dq   (q = rho, e, S)
//   evaluate  a*, dq* at the predicted state (pair sph/exlo)
//   correct   v = v0 + dt/2 (a + a*),  q = q0 + dt/2 (dq + dq*), radial return on S
// With "integrator staggered" the stress is advanced from the mid-step velocity instead
// (two force evaluations per step, kick-drift-kick):
//   kick, drift  v' = v + dt/2 a,   x += dt v'                          (initial_integrate)
//   evaluate     L, drho, de at x, v' with the stress of the start      (pre_force)
//   update       rho += dt drho,  S += dt dS(L) with the return map, e* = e + dt de
//   evaluate     a, de' at x, v' with the updated stress                (pair sph/exlo)
//   kick         v = v' + dt/2 a                                        (final_integrate)
// In both, the energy of the step is that of the work its kicks did, the heating rates
// taken at the kicks' mean velocities (sph_exlo_compatible_energy.h): the total energy
// changes by round-off only. For an undamped elastic wave the staggered scheme is the
// Stormer-Verlet map, whose amplitude neither grows nor decays below omega dt = 2; the
// predictor-corrector grows by (omega dt)^4 / 8 per step (bench/integrator_growth.py),
// which only a viscosity that damps every compression hides. That growth takes its
// energy from the internal energy, and the watchdog reads it as the integration error
// of the energy (doc/src/extremes.rst, "Energy of an undamped elastic flow").
// The rates of the last evaluation are part of the per-atom state. A step therefore
// depends only on what is stored, and a run split by write_restart/read_restart or
// by several run commands continues exactly as an uninterrupted one. The fix is the
// only owner of the state: it forward-communicates it to the ghost atoms before every
// force evaluation, and the stress of each particle is updated by StressUpdate
// (sph_exlo_stress_update.h) at the predictor and the corrector.

#include "fix_sph_exlo.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include "sph_exlo_args.h"
#include "sph_exlo_compatible_energy.h"
#include "sph_exlo_guards.h"
#include "sph_exlo_state.h"
#include "sph_exlo_stress_update.h"
#include "sph_exlo_timestep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHExlo_NS;

// custom per-atom properties (fix property/atom d_NAME) that set the initial state of
// new atoms and carry it through write_data / read_data: name and state column
static const char *const STATE_PROPERTY_NAMES[] = {"sph_rho",  "sph_e",     "sph_sxx", "sph_syy",
                                                   "sph_szz",  "sph_sxy",   "sph_sxz", "sph_syz",
                                                   "sph_epsp", "sph_damage"};
static const int STATE_PROPERTY_COLUMNS[] = {
    State::RHO,   State::ENERGY, State::S,     State::S + 1, State::S + 2,
    State::S + 3, State::S + 4,  State::S + 5, State::EPSP,  State::DAMAGE};

// what a ghost atom needs of the state: rho, e, S(6), v(3), damage, pressure, sound speed,
// for a viscosity that reconstructs the velocity the gradient of the last step (9), and
// for contact friction the acceleration of the last step (3)
static constexpr int FORWARD_SIZE = 14;
static constexpr int FORWARD_GRADIENT_SIZE = 9;
static constexpr int FORWARD_ACCELERATION_SIZE = 3;

/* ---------------------------------------------------------------------- */

FixSPHExlo::FixSPHExlo(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), state(nullptr), materials(nullptr), rates(nullptr), h(0.0), cfl(0.0),
    dtmin(0.0), dtmax(0.0), dtmin_fraction(1.0e-3), dt_initialized(0), xsph_eps(0.0), energy_on(1),
    contact_heat(0.0)
{
  time_integrate = 1;
  create_attribute = 1;
  restart_peratom = 1;
  restart_global = 1;
  peratom_flag = 1;
  size_peratom_cols = State::NCOLUMNS;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extvector = 1;
  extlist = new int[7]{1, 1, 1, 0, 1, 1, 1};    // size_vector values: the time step is intensive
  comm_forward = FORWARD_SIZE;
  wd_header = 1;    // only to warn when write_data cannot hold the state
  for (int &index : property_index) index = -1;

  // the real-valued keywords: the member each sets and the interval of its admissible
  // values (the lower bound included or not, the upper bound included)
  struct RealKeyword {
    const char *name;
    double *value;
    double lower;
    bool lower_inclusive;
    double upper;
    const char *interval;
  };
  const RealKeyword real_keywords[] = {{"cfl", &cfl, 0.0, false, 1.0, "in (0,1]"},
                                       {"dtmin", &dtmin, 0.0, false, HUGE_VAL, "> 0"},
                                       {"dtmax", &dtmax, 0.0, false, HUGE_VAL, "> 0"},
                                       {"xsph", &xsph_eps, 0.0, true, 1.0, "in [0,1]"}};

  guards = std::make_unique<SPHExloGuards>(lmp, "fix sph/exlo");
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    const int next = guards->settings(narg, arg, iarg);
    if (next != iarg) {
      iarg = next;
      continue;
    }
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix sph/exlo " + key, error);
    const RealKeyword *real = nullptr;
    for (const auto &keyword : real_keywords)
      if (key == keyword.name) real = &keyword;
    if (real) {
      const double value = numeric_arg(error, "fix sph/exlo", key, arg[iarg + 1]);
      const bool above = real->lower_inclusive ? value >= real->lower : value > real->lower;
      if (!(above && value <= real->upper))
        error->all(FLERR, "fix sph/exlo: {} must be {}, got {}", key, real->interval,
                   arg[iarg + 1]);
      *real->value = value;
    } else if (key == "energy") {
      energy_on = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "integrator") {
      integrator = choice_arg(error, "fix sph/exlo", key, arg[iarg + 1], {"pc", "staggered"});
    } else {
      error->all(FLERR, "fix sph/exlo: unknown keyword {}", key);
    }
    iarg += 2;
  }
  if (dtmin > 0.0 && dtmax > 0.0 && dtmin > dtmax)
    error->all(FLERR, "fix sph/exlo: dtmin {} is larger than dtmax {}", dtmin, dtmax);
  if ((dtmin > 0.0 || dtmax > 0.0) && cfl == 0.0)
    error->all(FLERR, "fix sph/exlo: dtmin and dtmax need the cfl keyword");

  check_restart_id();

  FixSPHExlo::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixSPHExlo::set_arrays(i);
}

/* ----------------------------------------------------------------------
   read_restart keeps the restart records of the fixes by fix ID and style, and
   hands them to a new fix only if both match; the others are dropped at the next
   run with a line in the log. For this fix that would be the whole SPH state
   (density, energy, stress, plastic strain, the rates of the last step), and the
   run would start again from the reference state of the materials. Modify holds
   the IDs of those records as protected members and discards them at its init():
   they are read here through member pointers, which a class derived from Modify
   may form, while the records still exist (in the constructor).
------------------------------------------------------------------------- */

namespace {
struct RestartRecords : public Modify {
  static char **Modify::*peratom_ids() { return &RestartRecords::id_restart_peratom; }
  static char **Modify::*peratom_styles() { return &RestartRecords::style_restart_peratom; }
  static char **Modify::*global_ids() { return &RestartRecords::id_restart_global; }
  static char **Modify::*global_styles() { return &RestartRecords::style_restart_global; }
};
}    // namespace

void FixSPHExlo::check_restart_id()
{
  auto other_id = [&](int count, char **ids, char **styles) -> std::string {
    for (int i = 0; i < count; i++)
      if (utils::strip_style_suffix(styles[i], lmp) == "sph/exlo" && strcmp(ids[i], id) != 0)
        return ids[i];
    return "";
  };
  std::string found = other_id(modify->nfix_restart_peratom, modify->*RestartRecords::peratom_ids(),
                               modify->*RestartRecords::peratom_styles());
  if (found.empty())
    found = other_id(modify->nfix_restart_global, modify->*RestartRecords::global_ids(),
                     modify->*RestartRecords::global_styles());
  if (!found.empty())
    error->all(FLERR,
               "fix sph/exlo: the restart file holds the SPH state (density, energy, stress, "
               "plastic strain) of fix ID {}, but this fix has ID {}; LAMMPS gives restart "
               "state only to a fix of the same ID, and the run would start again from the "
               "reference state of the materials. Define the fix with the original ID: fix {} "
               "{} sph/exlo ...",
               found, id, found, group->names[igroup]);
}

/* ---------------------------------------------------------------------- */

FixSPHExlo::~FixSPHExlo()
{
  if (modify->get_fix_by_id(id)) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(state);
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixSPHExlo::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::init()
{
  // the pair style of this package hands over its materials and rates (extract)
  int dim = 0;
  materials = nullptr;
  rates = nullptr;
  if (force->pair) {
    materials = static_cast<const MaterialTable *>(force->pair->extract("sph/exlo:materials", dim));
    rates = static_cast<const ParticleRates *>(force->pair->extract("sph/exlo:rates", dim));
  }
  if (!materials || !rates)
    error->all(FLERR, "fix sph/exlo requires pair_style sph/exlo or sph/exlo/rz, got {}",
               force->pair_style ? force->pair_style : "none");
  h = *static_cast<double *>(force->pair->extract("h", dim));
  // comm->init(), after this, sizes the buffers from comm_forward
  const auto *wants = static_cast<int *>(force->pair->extract("sph/exlo:ghost_gradient", dim));
  forward_gradient = wants && *wants;
  const auto *wants_acc =
      static_cast<int *>(force->pair->extract("sph/exlo:ghost_acceleration", dim));
  forward_acceleration = wants_acc && *wants_acc;
  comm_forward = FORWARD_SIZE + (forward_gradient ? FORWARD_GRADIENT_SIZE : 0) +
      (forward_acceleration ? FORWARD_ACCELERATION_SIZE : 0);
  // a Courant factor beyond what the viscosity model's signal speed was measured stable at
  const auto *limit = static_cast<double *>(force->pair->extract("sph/exlo:stable_cfl", dim));
  const auto *viscosity_name =
      static_cast<const char *>(force->pair->extract("sph/exlo:viscosity", dim));
  guards->set_stable_courant(limit ? *limit : 1.0, viscosity_name ? viscosity_name : "model");
  if (limit && cfl > *limit && comm->me == 0 && !cfl_warned) {
    error->warning(FLERR,
                   "fix sph/exlo: cfl {} is above {}, the largest Courant factor measured stable "
                   "with the viscosity model of pair_style {}; the run may become unstable",
                   cfl, *limit, force->pair_style);
    cfl_warned = true;
  }
  if (modify->get_fix_by_style("^sph/exlo$").size() != 1)
    error->all(FLERR, "fix sph/exlo: only one fix sph/exlo may be defined");
  if (!energy_on)
    for (int t = 1; t <= atom->ntypes; t++) {
      const Material &mat = material(t);
      if (mat.eos->uses_energy() || mat.strength->uses_energy())
        error->all(FLERR,
                   "fix sph/exlo: energy no, but material {} (atom type {}) depends on the "
                   "internal energy through its {} {}",
                   mat.name, t, mat.eos->uses_energy() ? "eos" : "strength",
                   mat.eos->uses_energy() ? mat.eos->style() : mat.strength->style());
    }
  guards->init(groupbit, energy_on != 0);
  atom_loops.set_threads(comm->nthreads);
  // the friction of walls and contact reads the predicted velocity of the
  // predictor-corrector, which the staggered integrator does not have
  if (integrator == STAGGERED) {
    if (forward_acceleration)
      error->all(FLERR,
                 "fix sph/exlo: integrator staggered does not support contact friction "
                 "(pair keyword contact with friction > 0); use integrator pc");
    for (auto *ifix : modify->get_fix_by_style("^wall/sph/exlo$")) {
      const auto *mu = static_cast<double *>(ifix->extract("sph/exlo:friction", dim));
      if (mu && *mu > 0.0)
        error->all(FLERR,
                   "fix sph/exlo: integrator staggered does not support the wall friction of "
                   "fix {} (friction {}); use integrator pc",
                   ifix->id, *mu);
    }
  }
  step_members.clear();
  for (auto *ifix : modify->get_fix_by_style("^wall/sph/exlo$")) {
    auto *member = static_cast<StepMember *>(ifix->extract("sph/exlo:step_member", dim));
    if (member) step_members.push_back(member);
  }
  find_state_properties();
  if (!masses_checked) {
    // atoms that already have a state before the first set-up of this fix came from a
    // restart file; with a mass record in it (or none checked yet) that is handled there
    evolved_types.assign(atom->ntypes + 1, 0);
    if (restart_masses == RESTART_WITHOUT_MASSES || restart_masses == RESTART_CHECKED)
      for (int i = 0; i < atom->nlocal; i++)
        if (state[i][State::INITIALIZED] != 0.0) evolved_types[atom->type[i]] = 1;
  }
  initialize_new_atoms();
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::find_state_properties()
{
  for (std::size_t k = 0; k < std::size(STATE_PROPERTY_NAMES); k++) {
    int flag = 0, cols = 0;
    const int index = atom->find_custom(STATE_PROPERTY_NAMES[k], flag, cols);
    if (index >= 0 && (flag != 1 || cols != 0))
      error->all(FLERR,
                 "fix sph/exlo: the custom property {} must be a per-atom floating-point vector "
                 "(fix property/atom d_{})",
                 STATE_PROPERTY_NAMES[k], STATE_PROPERTY_NAMES[k]);
    property_index[k] = index;
  }
}

/* ----------------------------------------------------------------------
   atoms created since the last run start at the reference state of their material
------------------------------------------------------------------------- */

void FixSPHExlo::initialize_new_atoms()
{
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (state[i][State::INITIALIZED] != 0.0) continue;
    state[i][State::RHO] = material(type[i]).rho0;
    state[i][State::ENERGY] = 0.0;
    for (int k = 0; k < 6; k++) state[i][State::S + k] = 0.0;
    state[i][State::EPSP] = 0.0;
    // values given through fix property/atom d_sph_rho ... (a density of 0 is unset)
    for (std::size_t k = 0; k < std::size(STATE_PROPERTY_NAMES); k++) {
      if (property_index[k] < 0) continue;
      const double value = atom->dvector[property_index[k]][i];
      if (STATE_PROPERTY_COLUMNS[k] != State::RHO || value > 0.0)
        state[i][STATE_PROPERTY_COLUMNS[k]] = value;
    }
    // a density away from rho0, a deviator or a plastic strain is a deformed body (a
    // data file written by a run): its spacing is not that of the reference lattice
    if (!masses_checked && type[i] < static_cast<int>(evolved_types.size()) &&
        State::deformed(state[i], material(type[i]).rho0))
      evolved_types[type[i]] = 1;
    state[i][State::INITIALIZED] = 1.0;
    state[i][State::HAS_RATES] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   store the rates of the force evaluation just done as the rates of the step
------------------------------------------------------------------------- */

void FixSPHExlo::capture_rates(int only_missing)
{
  double **f = atom->f;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *s = state[i];
    if (only_missing && s[State::HAS_RATES] != 0.0) continue;
    const double inv_m = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) s[State::ACC + k] = f[i][k] * inv_m;
    s[State::DRHO] = rates->drho[i];
    s[State::DENERGY] = rates->denergy[i];
    StressUpdate::deviator_rate(material(type[i]), s, rates->vgrad[i], &s[State::DS]);
    for (int k = 0; k < 9; k++) s[State::VGRAD + k] = rates->vgrad[i][k];
    for (int k = 0; k < 3; k++) s[State::XSPH + k] = rates->xsph[i][k];
    s[State::HAS_RATES] = 1.0;
    for (int k = 0; k < 3; k++) s[State::V_END + k] = atom->v[i][k];
    s[State::RHO_END] = s[State::RHO];
    s[State::ENERGY_END] = s[State::ENERGY];
    domain->unmap(atom->x[i], atom->image[i], &s[State::X_END]);
  }
}

/* ----------------------------------------------------------------------
   before the force evaluation of setup: the pressure and sound speed of the
   state as it is now (a restart, a changed density or energy), and the ghosts
------------------------------------------------------------------------- */

void FixSPHExlo::setup_pre_force(int /*vflag*/)
{
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (state[i][State::INITIALIZED] != 0.0)
      StressUpdate::equation_of_state(material(type[i]), state[i]);
  comm->forward_comm(this);
}

void FixSPHExlo::pre_force(int /*vflag*/)
{
  comm->forward_comm(this);
  if (integrator == STAGGERED) staggered_stress_update();
}

/* ----------------------------------------------------------------------
   integrator staggered: the rates at the drifted positions and the mid-step
   velocity (an evaluation of the pair style of its own), the density, stress and
   energy advanced with them, and the new state sent to the ghosts for the force
   evaluation of the step. The forces of this evaluation are dropped: those of the
   step come from the updated stress.
------------------------------------------------------------------------- */

void FixSPHExlo::staggered_stress_update()
{
  // the rates of the midpoint rule: the mid-step velocity at the mid-step positions
  // x - dt/2 v' (ghosts alike: they carry v' since the forward communication)
  double **x = atom->x;
  double **v = atom->v;
  const int nall = atom->nlocal + atom->nghost;
  const double half_step = 0.5 * update->dt;
  positions_end.resize(3 * static_cast<std::size_t>(nall));
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) {
      positions_end[3 * i + k] = x[i][k];
      x[i][k] -= half_step * v[i][k];
    }
  force->pair->compute(0, 0);
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) x[i][k] = positions_end[3 * i + k];
  double **f = atom->f;
  for (int i = 0; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = 0.0;

  const int *mask = atom->mask;
  const int *type = atom->type;
  const double dt = update->dt;
  const double half_dt = 0.5 * dt;
  std::atomic<bool> failed{false};
  atom_loops.for_each(atom->nlocal, [&](int i) {
    if (!(mask[i] & groupbit)) return;
    double *s = state[i];
    const Material &mat = material(type[i]);
    const double *L = rates->vgrad[i];
    s[State::DRHO] = rates->drho[i];
    for (int k = 0; k < 9; k++) s[State::VGRAD + k] = L[k];
    for (int k = 0; k < 3; k++) s[State::XSPH + k] = rates->xsph[i][k];
    s[State::STRAIN_RATE] = StressUpdate::equivalent_strain_rate(L);
    s[State::RHO] = rates->rho_sum ? rates->rho_sum[i] : s[State::RHO_START] + dt * s[State::DRHO];
    // the energy the pressure of the force evaluation sees; the step's energy comes from
    // the work of its kicks in final_integrate, with the rate kept in State::DENERGY
    if (energy_on) s[State::ENERGY] = s[State::ENERGY_START] + dt * rates->denergy[i];
    // the rate at the start deviator: S = S0 + dt dS, i.e. both halves of the corrector
    // with the same rate (return map, plastic strain, failure and EOS as there)
    double dS[6];
    StressUpdate::deviator_rate(mat, s, L, dS);
    for (int k = 0; k < 6; k++) s[State::DS + k] = dS[k];
    StressUpdate::correct(mat, s, dS, half_dt);
    if (!state_finite(i)) failed.store(true, std::memory_order_relaxed);
  });
  if (failed)
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit) check_state(i, "stress update");
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::setup(int /*vflag*/)
{
  // a velocity, density or energy changed since the last step (velocity command,
  // Python) makes the stored rates stale: take those atoms' rates from this setup's
  // force evaluation
  // (and the adaptive step, which depends on the velocities)
  double **v = atom->v;
  const bool summation = rates->rho_sum != nullptr;
  check_moved_atoms();
  // with density by summation the pair style has just summed rho at this state
  if (summation)
    for (int i = 0; i < atom->nlocal; i++) {
      state[i][State::RHO] = rates->rho_sum[i];
      StressUpdate::equation_of_state(material(atom->type[i]), state[i]);
    }
  int changed = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    double *s = state[i];
    if (s[State::HAS_RATES] == 0.0) continue;
    for (int k = 0; k < 3; k++)
      if (v[i][k] != s[State::V_END + k]) s[State::HAS_RATES] = 0.0;
    // (with density by summation the pair style has just recomputed rho itself)
    if ((!summation && s[State::RHO] != s[State::RHO_END]) ||
        s[State::ENERGY] != s[State::ENERGY_END])
      s[State::HAS_RATES] = 0.0;
    if (s[State::HAS_RATES] == 0.0) changed = 1;
  }
  int any_changed = 0;
  MPI_Allreduce(&changed, &any_changed, 1, MPI_INT, MPI_MAX, world);
  if (any_changed) dt_initialized = 0;

  // the force evaluation of setup only fills in atoms that have no stored rates yet;
  // stored rates (continued run, restart) are kept so the trajectory does not change
  capture_rates(1);

  output_sums_step = -1;
  // the set-up is not a step: its reductions are not counted against the one per step
  double signal = 0.0;
  if (cfl > 0.0 && !dt_initialized) {
    int ilimit = -1;
    const double local = local_signal(ilimit);
    MPI_Allreduce(&local, &signal, 1, MPI_DOUBLE, MPI_MAX, world);
    const double dt = step_of_signal(cfl, signal);
    if (dtmin == 0.0) dtmin = dtmin_fraction * dt;
    if (dt < dtmin) {
      const LimitingAtom limit = limiting_atom();
      error->all(FLERR,
                 "fix sph/exlo: stable time step {:.6g} at the start is already below dtmin "
                 "{:.6g}; limited by atom {} (longitudinal sound speed {:.6g}, speed {:.6g})",
                 dt, dtmin, limit.tag, limit.c_long, limit.speed);
    }
    dt_initialized = 1;
    apply_dt(dtmax > 0.0 ? std::fmin(dt, dtmax) : dt);
    utils::logmesg(lmp, "fix sph/exlo: adaptive time step, cfl {} initial dt {:.6g} dtmin {:.6g}\n",
                   cfl, update->dt, dtmin);
  }
  integration_energy = 0.0;    // the watchdog's integration error counts from the run's start
  guards->start_run(energy_terms(), energy_floor());
  if (cfl == 0.0) {
    int ilimit = -1;
    const double local = local_signal(ilimit);
    MPI_Allreduce(&local, &signal, 1, MPI_DOUBLE, MPI_MAX, world);
    guards->check_time_step(update->dt, step_of_signal(1.0, signal), [this]() {
      return limiting_atom().tag;
    });
  }
  if (group->count(igroup) == 0 && atom->natoms > 0)
    error->all(FLERR,
               "fix sph/exlo: group {} holds none of the {} atoms: nothing would be integrated",
               group->names[igroup], atom->natoms);
  if (!masses_checked) {
    std::vector<int> evolved(evolved_types.size(), 0);
    MPI_Allreduce(evolved_types.data(), evolved.data(), evolved.size(), MPI_INT, MPI_MAX, world);
    guards->check_masses(*materials, rates->nearest, evolved);
  }
  masses_checked = true;
}

/* ----------------------------------------------------------------------
   atoms moved between runs by a command (change_box ... remap, displace_atoms,
   set) keep the density and stress of where they were: say so, and take their
   rates from this setup's force evaluation
------------------------------------------------------------------------- */

void FixSPHExlo::check_moved_atoms()
{
  const double tolerance = 1.0e-9 * std::max({domain->xprd, domain->yprd, domain->zprd});
  bigint moved = 0, total = 0;
  tagint first = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    double *s = state[i];
    if (s[State::HAS_RATES] == 0.0) continue;
    double xu[3];
    domain->unmap(atom->x[i], atom->image[i], xu);
    bool shifted = false;
    for (int k = 0; k < domain->dimension; k++)
      if (std::fabs(xu[k] - s[State::X_END + k]) > tolerance) shifted = true;
    if (!shifted) continue;
    if (moved++ == 0) first = atom->tag[i];
    s[State::HAS_RATES] = 0.0;
  }
  MPI_Allreduce(&moved, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (total > 0 && comm->me == 0)
    error->warning(FLERR,
                   "fix sph/exlo: {} atoms moved since the last run without the SPH equations "
                   "(change_box ... remap, displace_atoms, set; first on rank 0: atom {}); their "
                   "density, energy and stress were not updated with that deformation",
                   total, first);
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::initial_integrate(int /*vflag*/)
{
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const double dt = update->dt;
  const double half_dt2 = 0.5 * dt * dt;
  bool fixed_boundary = false;
  for (int k = 0; k < dim; k++)
    if (domain->boundary[k][0] == 1 || domain->boundary[k][1] == 1) fixed_boundary = true;

  const bool staggered = integrator == STAGGERED;
  atom_threads = atom_loops.fewest_threads();    // of the step just completed
  atom_loops.clear();
  std::atomic<bool> failed{false};
  atom_loops.for_each(nlocal, [&](int i) {
    if (!(mask[i] & groupbit)) return;
    double *s = state[i];
    for (int k = 0; k < 3; k++) s[State::V_START + k] = v[i][k];
    s[State::RHO_START] = s[State::RHO];
    s[State::ENERGY_START] = s[State::ENERGY];
    for (int k = 0; k < 6; k++) s[State::S_START + k] = s[State::S + k];

    for (int k = 0; k < dim; k++) {
      x[i][k] += dt * (v[i][k] + xsph_eps * s[State::XSPH + k]) + half_dt2 * s[State::ACC + k];
      v[i][k] += (staggered ? 0.5 * dt : dt) * s[State::ACC + k];
    }
    // staggered: density, energy and stress are advanced in pre_force
    if (staggered) {
      if (fixed_boundary && !inside_box(i)) failed.store(true, std::memory_order_relaxed);
      return;
    }
    s[State::RHO] += dt * s[State::DRHO];
    if (energy_on) s[State::ENERGY] += dt * s[State::DENERGY];
    const Material &mat = material(type[i]);
    StressUpdate::predict(mat, s, dt);
    if (!(s[State::RHO] > 0.0) || (fixed_boundary && !inside_box(i)))
      failed.store(true, std::memory_order_relaxed);
    StressUpdate::equation_of_state(mat, s);
  });
  // the first atom in order that failed, with the message the serial loop gave
  if (failed)
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      if (!(state[i][State::RHO] > 0.0)) check_state(i, "predictor");
      if (fixed_boundary) check_box(i);
    }
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const double half_dt = 0.5 * update->dt;
  const double *de = rates->denergy;
  double **L = rates->vgrad;
  const bool staggered = integrator == STAGGERED;

  kick_energy.assign(nlocal, 0.0);
  std::atomic<bool> failed{false};
  atom_loops.for_each(nlocal, [&](int i) {
    if (!(mask[i] & groupbit)) return;
    double *s = state[i];
    const double inv_m = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    if (staggered) {
      // the second half kick, and the energy of the work of both half kicks
      // (sph_exlo_compatible_energy.h)
      double a_old[3], a_new[3], v_mid[3], mean_first[3], mean_second[3];
      for (int k = 0; k < dim; k++) {
        a_old[k] = s[State::ACC + k];
        a_new[k] = f[i][k] * inv_m;
        v_mid[k] = v[i][k];
        v[i][k] += half_dt * a_new[k];
        mean_first[k] = 0.5 * (s[State::V_START + k] + v_mid[k]);
        mean_second[k] = 0.5 * (v_mid[k] + v[i][k]);
        s[State::ACC + k] = a_new[k];
      }
      if (energy_on) {
        const double first =
            heating_at(s[State::DENERGY], a_old, mean_first, &s[State::V_START], dim);
        const double second = heating_at(de[i], a_new, mean_second, v_mid, dim);
        s[State::ENERGY] = s[State::ENERGY_START] + half_dt * (first + second);
        s[State::DENERGY] = heating_at(de[i], a_new, v[i], v_mid, dim);
        StressUpdate::equation_of_state(material(type[i]), s);
      }
    } else {
      s[State::STRAIN_RATE] = StressUpdate::equivalent_strain_rate(L[i]);
      correct_state(i, inv_m);
    }
    for (int k = 0; k < 3; k++) s[State::V_END + k] = v[i][k];
    s[State::RHO_END] = s[State::RHO];
    s[State::ENERGY_END] = s[State::ENERGY];
    domain->unmap(atom->x[i], atom->image[i], &s[State::X_END]);
    if (!state_finite(i)) failed.store(true, std::memory_order_relaxed);
  });
  if (failed)
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) check_state(i, "corrector");
  for (int i = 0; i < nlocal; i++) integration_energy += kick_energy[i];
}

/* ----------------------------------------------------------------------
   the corrector of the predictor-corrector for atom i
------------------------------------------------------------------------- */

void FixSPHExlo::correct_state(int i, double inv_m)
{
  double **v = atom->v;
  double **f = atom->f;
  const int *type = atom->type;
  const int dim = domain->dimension;
  const double half_dt = 0.5 * update->dt;
  const double *drho = rates->drho;
  const double *de = rates->denergy;
  double **L = rates->vgrad;
  double **xsph = rates->xsph;
  const double *rho_sum = rates->rho_sum;    // density by summation, else nullptr
  double *s = state[i];
  {
    double a_old[3], a_new[3], v_pred[3], mean[3];
    for (int k = 0; k < dim; k++) {
      a_old[k] = s[State::ACC + k];
      a_new[k] = f[i][k] * inv_m;
      v_pred[k] = v[i][k];
      v[i][k] = s[State::V_START + k] + half_dt * (a_old[k] + a_new[k]);
      mean[k] = 0.5 * (s[State::V_START + k] + v[i][k]);
      s[State::ACC + k] = a_new[k];
    }
    // with density by summation the pair style has just summed rho at this state
    if (rho_sum)
      s[State::RHO] = rho_sum[i];
    else
      s[State::RHO] = s[State::RHO_START] + half_dt * (s[State::DRHO] + drho[i]);
    s[State::DRHO] = drho[i];
    if (energy_on) {
      // the energy of the work both kicks did at the step's mean velocity
      // (sph_exlo_compatible_energy.h); the part the rates at the evaluation velocities
      // leave out is tallied for the watchdog
      const double first = heating_at(s[State::DENERGY], a_old, mean, &s[State::V_START], dim);
      const double second = heating_at(de[i], a_new, mean, v_pred, dim);
      s[State::ENERGY] = s[State::ENERGY_START] + half_dt * (first + second);
      kick_energy[i] = half_dt * (s[State::DENERGY] - first + de[i] - second) / inv_m;
      s[State::DENERGY] = heating_at(de[i], a_new, v[i], v_pred, dim);
    } else {
      s[State::DENERGY] = de[i];
    }
    for (int k = 0; k < 3; k++) s[State::XSPH + k] = xsph[i][k];
    for (int k = 0; k < 9; k++) s[State::VGRAD + k] = L[i][k];

    const Material &mat = material(type[i]);
    double dS[6];
    StressUpdate::deviator_rate(mat, s, L[i], dS);
    StressUpdate::correct(mat, s, dS, half_dt);
  }
}

/* ----------------------------------------------------------------------
   a fixed (non-periodic, not shrink-wrapped) boundary would lose an atom that
   crossed it silently at the next re-neighbouring: name it instead
------------------------------------------------------------------------- */

bool FixSPHExlo::inside_box(int i) const
{
  const double *x = atom->x[i];
  for (int k = 0; k < domain->dimension; k++) {
    if (domain->periodicity[k]) continue;
    const bool lo_fixed = domain->boundary[k][0] == 1, hi_fixed = domain->boundary[k][1] == 1;
    if ((lo_fixed && x[k] < domain->boxlo[k]) || (hi_fixed && x[k] >= domain->boxhi[k]))
      return false;
  }
  return true;
}

void FixSPHExlo::check_box(int i)
{
  const double *x = atom->x[i];
  for (int k = 0; k < domain->dimension; k++) {
    if (domain->periodicity[k]) continue;
    const bool lo_fixed = domain->boundary[k][0] == 1, hi_fixed = domain->boundary[k][1] == 1;
    if ((lo_fixed && x[k] < domain->boxlo[k]) || (hi_fixed && x[k] >= domain->boxhi[k]))
      error->one(
          FLERR,
          "fix sph/exlo: atom {} left the box ({} = {:.6g}, box {:.6g} to {:.6g}) at step {}",
          atom->tag[i], "xyz"[k], x[k], domain -> boxlo[k], domain -> boxhi[k],
          update -> ntimestep);
  }
}

/* ----------------------------------------------------------------------
   stop with a message naming the atom, the step and the quantity
------------------------------------------------------------------------- */

bool FixSPHExlo::state_finite(int i) const
{
  const double *s = state[i];
  const double *v = atom->v[i];
  const double *x = atom->x[i];
  bool finite =
      s[State::RHO] > 0.0 && std::isfinite(s[State::RHO]) && std::isfinite(s[State::ENERGY]);
  for (int k = 0; k < 6; k++) finite = finite && std::isfinite(s[State::S + k]);
  for (int k = 0; k < 3; k++) finite = finite && std::isfinite(v[k]) && std::isfinite(x[k]);
  return finite;
}

void FixSPHExlo::check_state(int i, const char *where)
{
  const double *s = state[i];
  const double *v = atom->v[i];
  const double *x = atom->x[i];
  const bigint step = update->ntimestep;
  const tagint tag = atom->tag[i];

  if (!(s[State::RHO] > 0.0) || !std::isfinite(s[State::RHO]))
    error->one(FLERR, "fix sph/exlo: atom {} has density {} at step {} ({})", tag, s[State::RHO],
               step, where);
  if (!std::isfinite(s[State::ENERGY]))
    error->one(FLERR, "fix sph/exlo: atom {} has internal energy {} at step {} ({})", tag,
               s[State::ENERGY], step, where);
  for (int k = 0; k < 6; k++)
    if (!std::isfinite(s[State::S + k]))
      error->one(FLERR,
                 "fix sph/exlo: atom {} has deviatoric stress component {} = {} at step {} ({})",
                 tag, k + 1, s[State::S + k], step, where);
  for (int k = 0; k < 3; k++)
    if (!std::isfinite(v[k]) || !std::isfinite(x[k]))
      error->one(FLERR, "fix sph/exlo: atom {} has non-finite position or velocity at step {} ({})",
                 tag, step, where);
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::end_of_step()
{
  // the walls' end of step (put-back of particles that crossed, work of this step's dt)
  // first, so that their values travel in this step's reduction
  for (auto *member : step_members) member->end_step_local();
  // this rank's heat of contact friction of this step's force evaluation, before dt
  // changes; it is summed over the ranks only for output
  if (forward_acceleration) contact_heat += rates->contact_heat * update->dt;
  output_sums_step = -1;

  // the one global reduction of the step: the largest signal speed, the walls' counts
  // and, on the steps the watchdog checks, the energy terms
  const bigint step = update->ntimestep;
  StepReduction reduction;
  int ilimit = -1;
  const int signal_slot = reduction.add_max(local_signal(ilimit));
  for (auto *member : step_members) member->add_step_values(reduction);
  const bool energy_step = guards->energy_due(step);
  int energy_slot = -1;
  if (energy_step) {
    double local[3];
    local_energies(local);
    energy_slot = reduction.add_sum(local[0]);
    reduction.add_sum(local[1]);
    reduction.add_sum(local[2]);
    reduction.add_sum(local_wall_work());
    reduction.add_sum(integration_energy);
  }
  reduction.reduce(world);
  for (auto *member : step_members) member->take_step_values(reduction);
  if (energy_step) guards->check_energy(energy_terms(reduction, energy_slot), step);

  const double signal = reduction.max(signal_slot);
  if (cfl == 0.0) {
    guards->check_time_step(update->dt, step_of_signal(1.0, signal), [this]() {
      return limiting_atom().tag;
    });
    return;
  }
  double dt = step_of_signal(cfl, signal);
  if (dt < dtmin) {
    const LimitingAtom limit = limiting_atom();
    error->all(FLERR,
               "fix sph/exlo: stable time step {:.6g} fell below dtmin {:.6g} at step {}; limited "
               "by atom {} (longitudinal sound speed {:.6g}, speed {:.6g})",
               dt, dtmin, step, limit.tag, limit.c_long, limit.speed);
  }
  if (dtmax > 0.0) dt = std::fmin(dt, dtmax);
  apply_dt(dt);
}

/* ----------------------------------------------------------------------
   the step courant h / max_i signal_i (sph_exlo_timestep.h) from the rates of
   the last force evaluation and the current density and velocity
------------------------------------------------------------------------- */

double FixSPHExlo::longitudinal_speed_of(int i) const
{
  return longitudinal_speed(rates->sound_speed[i],
                            material(atom->type[i]).strength->shear_modulus(),
                            state[i][State::RHO]);
}

double FixSPHExlo::local_signal(int &ilimit)
{
  double **v = atom->v;
  const double *viscous = rates->viscous_signal;
  const double *contact_omega = rates->contact_frequency;    // nullptr without contact
  // the signals per atom on the threads, then the largest in atom order (the first of
  // equal ones, as a serial loop finds it)
  const int nlocal = atom->nlocal;
  signal_work.resize(nlocal);
  atom_loops.for_each(nlocal, [&](int i) {
    const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double h_omega = contact_omega ? h * contact_omega[i] : 0.0;
    signal_work[i] = signal_speed(longitudinal_speed_of(i), speed, viscous[i], h_omega);
  });
  double largest = 0.0;
  ilimit = -1;
  for (int i = 0; i < nlocal; i++)
    if (signal_work[i] > largest) {
      largest = signal_work[i];
      ilimit = i;
    }
  return largest;
}

double FixSPHExlo::step_of_signal(double courant, double signal) const
{
  if (!(signal > 0.0))
    error->all(FLERR, "fix sph/exlo: no signal speed to set the time step from (no atoms?)");
  return courant * h / signal;
}

FixSPHExlo::LimitingAtom FixSPHExlo::limiting_atom()
{
  int ilimit = -1;
  struct {
    double value;
    int rank;
  } local{local_signal(ilimit), comm->me}, global{0.0, 0};
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  double info[3] = {0.0, 0.0, 0.0};
  if (comm->me == global.rank && ilimit >= 0) {
    double **v = atom->v;
    info[0] = atom->tag[ilimit];
    info[1] = longitudinal_speed_of(ilimit);
    info[2] = std::sqrt(v[ilimit][0] * v[ilimit][0] + v[ilimit][1] * v[ilimit][1] +
                        v[ilimit][2] * v[ilimit][2]);
  }
  MPI_Bcast(info, 3, MPI_DOUBLE, global.rank, world);
  LimitingAtom limit;
  limit.tag = static_cast<tagint>(info[0]);
  limit.c_long = info[1];
  limit.speed = info[2];
  return limit;
}

/* ----------------------------------------------------------------------
   change the time step the way fix dt/reset does
------------------------------------------------------------------------- */

void FixSPHExlo::apply_dt(double dt)
{
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

void FixSPHExlo::reset_dt() {}

/* ----------------------------------------------------------------------
   the terms of the energy balance of the watchdog: those of this fix and the
   work done by the material on the walls (fix wall/sph/exlo), which left the body
------------------------------------------------------------------------- */

SPHExloGuards::EnergyTerms FixSPHExlo::energy_terms()
{
  double local[5], global[5];
  local_energies(local);
  local[3] = local_wall_work();
  local[4] = integration_energy;
  MPI_Allreduce(local, global, 5, MPI_DOUBLE, MPI_SUM, world);
  SPHExloGuards::EnergyTerms terms;
  terms.kinetic = global[0];
  terms.internal = global[1];
  terms.contact = global[2];
  terms.wall_work = global[3];
  terms.integration = global[4];
  return terms;
}

SPHExloGuards::EnergyTerms FixSPHExlo::energy_terms(const StepReduction &reduction, int first)
{
  SPHExloGuards::EnergyTerms terms;
  terms.kinetic = reduction.sum(first);
  terms.internal = reduction.sum(first + 1);
  terms.contact = reduction.sum(first + 2);
  terms.wall_work = reduction.sum(first + 3);
  terms.integration = reduction.sum(first + 4);
  return terms;
}

double FixSPHExlo::local_wall_work() const
{
  double work = 0.0;
  for (const auto *member : step_members) work += member->local_work();
  return work;
}

void FixSPHExlo::local_energies(double local[3]) const
{
  double **v = atom->v;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  local[0] = local[1] = 0.0;
  local[2] = rates ? rates->contact_energy : 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    local[0] += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    local[1] += m * state[i][State::ENERGY];
  }
}

// 1e-6 of sum m c_L^2 / 2, c_L the longitudinal sound speed at the state: an energy far
// above round-off for a body at rest (where the balance itself is zero), and far below
// any impact (the Taylor bar's is 2e-4 of its kinetic energy)
double FixSPHExlo::energy_floor()
{
  double local = 0.0, global = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    const double c =
        longitudinal_speed(state[i][State::SOUND_SPEED],
                           material(atom->type[i]).strength->shear_modulus(), state[i][State::RHO]);
    if (std::isfinite(c)) local += 0.5 * m * c * c;
  }
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
  return 1.0e-6 * global;
}

/* ----------------------------------------------------------------------
   global output: kinetic, internal, total energy of the group, time step, the
   energy of the contact potential between bodies (pair keyword contact), which
   is part of the total, the heat generated by contact friction, which is
   part of the internal energy, and the integration error of the energy since the
   run started (sph_exlo_compatible_energy.h), which is not
------------------------------------------------------------------------- */

double FixSPHExlo::compute_vector(int n)
{
  if (n == 3) return update->dt;
  // one reduction for all the sums of an output step (thermo asks for them one by one);
  // between runs they are reduced at every call, since a command may change them
  if (output_sums_step != update->ntimestep || update->whichflag == 0) {
    double local[5];
    local_energies(local);
    local[3] = contact_heat;
    local[4] = integration_energy;
    MPI_Allreduce(local, output_sums, 5, MPI_DOUBLE, MPI_SUM, world);
    output_sums_step = update->whichflag == 0 ? -1 : update->ntimestep;
  }
  if (n == 0) return output_sums[0];
  if (n == 1) return output_sums[1];
  if (n == 4) return output_sums[2];
  if (n == 5) return output_sums[3];
  if (n == 6) return output_sums[4];
  return output_sums[0] + output_sums[1] + output_sums[2];    // + 0.0 exactly without contact
}

/* ---------------------------------------------------------------------- */

void FixSPHExlo::grow_arrays(int nmax)
{
  memory->grow(state, nmax, State::NCOLUMNS, "sph/exlo:state");
  array_atom = state;
}

void FixSPHExlo::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(state[j], state[i], sizeof(double) * State::NCOLUMNS);
}

void FixSPHExlo::set_arrays(int i)
{
  for (int k = 0; k < State::NCOLUMNS; k++) state[i][k] = 0.0;
}

int FixSPHExlo::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < State::NCOLUMNS; k++) buf[k] = state[i][k];
  return State::NCOLUMNS;
}

int FixSPHExlo::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < State::NCOLUMNS; k++) state[nlocal][k] = buf[k];
  return State::NCOLUMNS;
}

int FixSPHExlo::pack_restart(int i, double *buf)
{
  // pack buf[0] this way because other fixes unpack it
  buf[0] = State::NCOLUMNS + 1;
  for (int k = 0; k < State::NCOLUMNS; k++) buf[k + 1] = state[i][k];
  // the position now: a wall that put a particle back after the corrector moved it
  // legitimately, and the continued run must not take that for another command
  domain->unmap(atom->x[i], atom->image[i], &buf[State::X_END + 1]);
  return State::NCOLUMNS + 1;
}

void FixSPHExlo::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  // skip to the nth set of extra values; unpack the first value this way
  // because other fixes pack it
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  // a file written with fewer columns leaves the rest at zero; the pressure and sound
  // speed are recomputed at setup
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  m++;
  for (int k = 0; k < State::NCOLUMNS; k++)
    state[nlocal][k] = k < stored ? extra[nlocal][m++] : 0.0;
  // no end position in the file: nothing to compare with at setup
  if (stored < State::NCOLUMNS)
    for (int k = 0; k < 3; k++) state[nlocal][State::X_END + k] = std::nan("");
}

int FixSPHExlo::size_restart(int /*nlocal*/)
{
  return State::NCOLUMNS + 1;
}

int FixSPHExlo::maxsize_restart()
{
  return State::NCOLUMNS + 1;
}

// The first value is minus the number of values that follow. Files written before the
// contact heat was added hold dt_initialized, dtmin and cfl only; their first value, 0
// or 1, is never negative. After the contact heat come the reference volumes of the
// mass check (SPHExloGuards::pack_mass_reference), absent in older files.
void FixSPHExlo::write_restart(FILE *fp)
{
  // every rank is here (Modify::write_restart): the heat is summed over them
  double heat = 0.0;
  MPI_Allreduce(&contact_heat, &heat, 1, MPI_DOUBLE, MPI_SUM, world);
  std::vector<double> list{0.0, static_cast<double>(dt_initialized), dtmin, cfl, heat};
  const std::vector<double> masses = guards->pack_mass_reference();
  list.insert(list.end(), masses.begin(), masses.end());
  list[0] = -static_cast<double>(list.size() - 1);
  if (comm->me == 0) {
    int size = list.size() * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixSPHExlo::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const bool counted = list[0] < 0.0;
  const int n = counted ? static_cast<int>(-list[0]) : 3;
  if (counted) list++;
  // every rank reads the record; the heat counts once, on rank 0
  contact_heat = (counted && comm->me == 0) ? list[3] : 0.0;
  // a restarted run keeps the automatic floor of the original run; an explicit
  // dtmin on the new fix command wins
  if (dtmin == 0.0) dtmin = list[1];
  // the step size in the restart file is already the adaptive one; only recompute it
  // if the new fix asks for adaptivity the old one did not have
  dt_initialized = (cfl > 0.0 && list[2] > 0.0) ? static_cast<int>(list[0]) : 0;
  restart_masses = RESTART_WITHOUT_MASSES;
  if (n > 4 && guards->unpack_mass_reference(list + 4, n - 4))
    restart_masses = guards->has_mass_reference() ? RESTART_CHECKED : RESTART_UNCHECKED;
}

double FixSPHExlo::memory_usage()
{
  return static_cast<double>(atom->nmax) * State::NCOLUMNS * sizeof(double);
}

/* ----------------------------------------------------------------------
   forward communication: what the pair style reads of the ghost atoms
------------------------------------------------------------------------- */

int FixSPHExlo::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  double **v = atom->v;
  int m = 0;
  for (int i = 0; i < n; i++) {
    const double *s = state[list[i]];
    const double *vj = v[list[i]];
    buf[m++] = s[State::RHO];
    buf[m++] = s[State::ENERGY];
    for (int k = 0; k < 6; k++) buf[m++] = s[State::S + k];
    for (int k = 0; k < 3; k++) buf[m++] = vj[k];
    buf[m++] = s[State::DAMAGE];
    buf[m++] = s[State::PRESSURE];
    buf[m++] = s[State::SOUND_SPEED];
    if (forward_gradient)
      for (int k = 0; k < 9; k++) buf[m++] = s[State::VGRAD + k];
    if (forward_acceleration)
      for (int k = 0; k < 3; k++) buf[m++] = s[State::ACC + k];
  }
  return m;
}

void FixSPHExlo::unpack_forward_comm(int n, int first, double *buf)
{
  double **v = atom->v;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    double *s = state[i];
    s[State::RHO] = buf[m++];
    s[State::ENERGY] = buf[m++];
    for (int k = 0; k < 6; k++) s[State::S + k] = buf[m++];
    for (int k = 0; k < 3; k++) v[i][k] = buf[m++];
    s[State::DAMAGE] = buf[m++];
    s[State::PRESSURE] = buf[m++];
    s[State::SOUND_SPEED] = buf[m++];
    if (forward_gradient)
      for (int k = 0; k < 9; k++) s[State::VGRAD + k] = buf[m++];
    if (forward_acceleration)
      for (int k = 0; k < 3; k++) s[State::ACC + k] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   xsph: the XSPH factor, which tells the pair style whether to form the sums
------------------------------------------------------------------------- */

void *FixSPHExlo::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "xsph") == 0) return (void *) &xsph_eps;
  // the fewest threads a per-atom loop of the last step ran on, for the tests
  if (strcmp(name, "sph/exlo:atom_threads") == 0) return (void *) &atom_threads;
  return nullptr;
}

/* ----------------------------------------------------------------------
   after every run the state goes into the custom properties d_sph_rho ... if
   they are defined, so that write_data writes it (fix property/atom section)
------------------------------------------------------------------------- */

void FixSPHExlo::post_run()
{
  guards->check_energy(energy_terms(), update->ntimestep);
  guards->end_run();
  // the positions at the end of the run, after the walls of the last step put back the
  // particles that crossed them (check_moved_atoms must not count those)
  for (int i = 0; i < atom->nlocal; i++)
    if (state[i][State::HAS_RATES] != 0.0)
      domain->unmap(atom->x[i], atom->image[i], &state[i][State::X_END]);
  for (std::size_t k = 0; k < std::size(STATE_PROPERTY_NAMES); k++) {
    if (property_index[k] < 0) continue;
    double *values = atom->dvector[property_index[k]];
    for (int i = 0; i < atom->nlocal; i++)
      if (state[i][State::INITIALIZED] != 0.0) values[i] = state[i][STATE_PROPERTY_COLUMNS[k]];
  }
}

/* ----------------------------------------------------------------------
   write_data (called on rank 0 for the header): without the custom properties
   the data file cannot hold the SPH state, and a run read from it would start
   from the reference state of the materials
------------------------------------------------------------------------- */

void FixSPHExlo::write_data_header(FILE * /*fp*/, int /*mth*/)
{
  int missing = 0;
  for (std::size_t k = 0; k < std::size(STATE_PROPERTY_NAMES); k++)
    if (property_index[k] < 0) missing++;
  if (missing)
    error->warning(FLERR,
                   "fix sph/exlo: write_data does not write the SPH state ({} of the {} "
                   "properties d_sph_rho d_sph_e d_sph_sxx ... d_sph_damage are not defined with "
                   "fix property/atom); a run read from the data file starts from the "
                   "reference state of the materials",
                   missing, std::size(STATE_PROPERTY_NAMES));
}
