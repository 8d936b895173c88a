/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// fix wall/sph/exlo: rigid planar walls made of reflected ghost particles. The fix
// only describes the planes; pair sph/exlo creates the mirror images inside its
// neighbour loop (so mirrors of LAMMPS ghost atoms come for free) and accumulates
// the reaction force on each wall here.
//
// Friction (keyword friction mu): the mirrors of a free-slip wall exert only a normal
// force. The pair style records, per particle, the normal force of each wall's mirrors;
// after the force evaluation (post_force, before fix sph/exlo's corrector reads the
// forces) each particle pushed by a wall gets the Coulomb force of sph_exlo_friction.h:
// the force that stops its tangential motion within the step, capped by mu times its
// normal force. With the predictor-corrector of fix sph/exlo the displacement of the
// next step is dt u_new, u_new = u + dt f/m, u = v - dt/2 a_old (v the predicted
// velocity, a_old the acceleration stored at the last step): u_new is the trial
// velocity, and a particle that sticks does not move in the next step. The friction
// work is turned into heat of the particle (its energy rate), so the energy of the
// material is conserved as without friction; the heat is also summed for output.

#include "fix_wall_sph_exlo.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include "sph_exlo_args.h"
#include "sph_exlo_friction.h"
#include "sph_exlo_interface.h"
#include "sph_exlo_state.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHExlo_NS;

static const char *const FACES[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

/* ---------------------------------------------------------------------- */

FixWallSPHExlo::FixWallSPHExlo(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), velocity(0.0), noslip(0), bonded(0), start_time(0.0), work(0.0),
    reflected(0), friction(0.0), friction_heat(0.0), fix_state(nullptr), rates(nullptr)
{
  const std::string cmd = "fix wall/sph/exlo";
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " " + key, error);
    int face = -1;
    for (int k = 0; k < 6; k++)
      if (key == FACES[k]) face = k;
    if (face >= 0) {
      Wall w{};
      w.axis = face / 2;
      w.side = (face % 2 == 0) ? 1 : -1;
      w.origin = numeric_arg(error, cmd, key, arg[iarg + 1]);
      if (w.axis == 2 && domain->dimension == 2)
        error->all(FLERR, "{}: no z wall in a 2d simulation", cmd);
      for (const auto &other : walls)
        if (other.axis == w.axis && other.side == w.side)
          error->all(FLERR, "{}: wall {} given twice", cmd, key);
      walls.push_back(w);
    } else if (key == "slip") {
      noslip = choice_arg(error, cmd, key, arg[iarg + 1], {"free", "no"});
    } else if (key == "contact") {
      bonded = choice_arg(error, cmd, key, arg[iarg + 1], {"unilateral", "bonded"});
    } else if (key == "velocity") {
      velocity = numeric_arg(error, cmd, key, arg[iarg + 1]);
    } else if (key == "friction") {
      friction = bounded_arg(error, cmd, key, arg[iarg + 1], 0.0, true);
    } else {
      error->all(FLERR, "{}: unknown keyword {}", cmd, key);
    }
    iarg += 2;
  }
  if (walls.empty()) error->all(FLERR, "{}: no wall given (use xlo, xhi, ylo, yhi, zlo, zhi)", cmd);
  // friction acts on the tangential motion that free-slip mirrors leave; slip no
  // reverses it in the mirrors, the sticking limit of its own (friction 0 adds nothing,
  // so that an input with a variable mu also runs with slip no)
  if (friction > 0.0 && noslip)
    error->all(FLERR,
               "{}: friction {} and slip no exclude each other (slip no is the sticking "
               "limit; friction needs the free-slip mirrors)",
               cmd, friction);

  for (const auto &w : walls)
    if (domain->periodicity[w.axis])
      error->all(FLERR, "{}: a wall normal to a periodic dimension is not allowed", cmd);

  restart_global = 1;
  vector_flag = 1;
  size_vector = walls.size() + 3;
  comm_reverse = friction > 0.0 ? walls.size() : 0;    // the normal forces on ghost atoms
  global_freq = 1;
  extvector = 1;
  start_time = current_time();
}

/* ---------------------------------------------------------------------- */

int FixWallSPHExlo::setmask()
{
  // without friction nothing is done between the force evaluation and the corrector
  // (its end of step is run by fix sph/exlo, which pair sph/exlo requires: StepMember)
  return friction > 0.0 ? POST_FORCE : 0;
}

/* ---------------------------------------------------------------------- */

void FixWallSPHExlo::init()
{
  if (!force->pair_match("^sph/exlo", 0))
    error->all(FLERR, "fix wall/sph/exlo requires pair_style sph/exlo");
  // the boundary may have changed since the fix was defined (change_box)
  for (const auto &w : walls)
    if (domain->periodicity[w.axis])
      error->all(FLERR,
                 "fix wall/sph/exlo: wall {} is normal to the periodic dimension {} (after "
                 "change_box?): a wall needs a non-periodic boundary",
                 face_name(w), "xyz"[w.axis]);
  if (friction > 0.0) {
    const auto owners = modify->get_fix_by_style("^sph/exlo$");
    fix_state = owners.empty() ? nullptr : owners.front();
    if (!fix_state)
      error->all(FLERR,
                 "fix wall/sph/exlo: friction needs fix sph/exlo (the integrator whose "
                 "stored accelerations give the tangential motion of a step)");
    int dim = 0;
    rates = static_cast<const ParticleRates *>(force->pair->extract("sph/exlo:rates", dim));
    check_force_order();
  }
}

/* ----------------------------------------------------------------------
   the sticking force balances the tangential force on a particle: forces added by
   fixes whose post_force runs after this one are not in it
------------------------------------------------------------------------- */

void FixWallSPHExlo::check_force_order()
{
  if (order_warned) return;
  bool after = false;
  for (int n = 0; n < modify->nfix; n++) {
    const Fix *ifix = modify->fix[n];
    if (ifix == this) {
      after = true;
      continue;
    }
    if (after && (modify->fmask[n] & POST_FORCE) && comm->me == 0)
      error->warning(FLERR,
                     "fix wall/sph/exlo {}: fix {} ({}) adds its forces after the wall "
                     "friction, which then does not hold against them; define it before "
                     "fix {}",
                     id, ifix->id, ifix->style, id);
    if (after && (modify->fmask[n] & POST_FORCE)) order_warned = true;
  }
}

void FixWallSPHExlo::setup(int /*vflag*/)
{
  output_sums_step = -1;
  // an atom behind a wall before the run is an input error
  check_crossing(false);
  if (update->ntimestep == 0) check_placement();
}

/* ----------------------------------------------------------------------
   at the start of a simulation the outer layer of particles should be half a
   particle spacing dp from a wall, so that its mirror layer continues the
   lattice. A particle closer than dp/4 has its mirror within dp/2 of it: the
   wall runs through a particle layer and compresses it. A body read from a data
   file with a deformed state (d_sph_* properties) starts at step 0 too, pressed
   against the wall: its deformed particles are not checked.
------------------------------------------------------------------------- */

void FixWallSPHExlo::check_placement()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  int dim = 0;
  const auto *materials =
      static_cast<const MaterialTable *>(force->pair->extract("sph/exlo:materials", dim));
  const auto owners = modify->get_fix_by_style("^sph/exlo$");
  double **state = owners.empty() ? nullptr : owners.front()->array_atom;
  for (const auto &w : walls) {
    const double plane = plane_position(w);
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      if (state && State::deformed(state[i], materials->of_type(atom->type[i]).rho0)) continue;
      const double dp = particle_spacing(i, materials->of_type(atom->type[i]).rho0);
      const double d = w.side * (x[i][w.axis] - plane);
      if (d < 0.25 * dp)
        error->one(FLERR,
                   "fix wall/sph/exlo: atom {} is {:.6g} from wall {} at {} = {:.6g}, less than a "
                   "quarter of its particle spacing {:.6g}: the wall runs through a particle "
                   "layer; place it half a spacing outside the outer layer (the spacing is "
                   "(m / rho0)^(1/d) of the mass {:.6g} of atom type {}: if the mass is not rho0 "
                   "times the volume per particle, the mass is the error)",
                   atom->tag[i], d, face_name(w), "xyz"[w.axis], plane, dp,
                   atom -> rmass ? atom -> rmass[i] : atom -> mass[atom->type[i]], atom -> type[i]);
    }
  }
}

// (m / rho0)^(1/d), with the ring mass m = 2 pi r rho0 A in axisymmetry
double FixWallSPHExlo::particle_spacing(int i, double rho0) const
{
  const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
  int dim = 0;
  const auto *rings = static_cast<const int *>(force->pair->extract("sph/exlo:axisymmetric", dim));
  return reference_spacing(m, rho0, domain->dimension, (rings && *rings) ? atom->x[i][0] : 0.0);
}

/* ---------------------------------------------------------------------- */

double FixWallSPHExlo::current_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

// where the plane of wall w is now: all walls of the fix move at the same velocity
double FixWallSPHExlo::plane_position(const Wall &w) const
{
  return w.origin + velocity * (current_time() - start_time);
}

// the face keyword of wall w (xlo ... zhi)
const char *FixWallSPHExlo::face_name(const Wall &w)
{
  return FACES[2 * w.axis + (w.side > 0 ? 0 : 1)];
}

void FixWallSPHExlo::append_planes(std::vector<MirrorPlane> &planes)
{
  for (auto &w : walls) {
    for (double &c : w.force) c = 0.0;
    MirrorPlane p;
    p.axis = w.axis;
    p.side = w.side;
    p.position = plane_position(w);
    p.velocity = velocity;
    p.noslip = noslip != 0;
    p.bonded = bonded != 0;
    p.force = w.force;
    if (friction > 0.0) {
      w.normal_force.assign(atom->nlocal + atom->nghost, 0.0);
      p.normal_force = w.normal_force.data();
    }
    planes.push_back(p);
  }
}

/* ----------------------------------------------------------------------
   Coulomb friction of every particle that the mirrors of a wall push away from
   it (see the top of the file). Runs after the force evaluation, before the
   corrector of fix sph/exlo, which then integrates the friction force and heat.
------------------------------------------------------------------------- */

void FixWallSPHExlo::post_force(int /*vflag*/)
{
  // the normal forces that the pair put on ghost atoms belong to their owners
  if (force->newton_pair) comm->reverse_comm(this);

  double **v = atom->v;
  double **f = atom->f;
  double **state = fix_state->array_atom;
  double *denergy = rates->denergy;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int dim = domain->dimension;
  const double dt = update->dt;
  double heat = 0.0;

  for (const auto &w : walls) {
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit) || !(w.normal_force[i] > 0.0)) continue;
      const double m = rmass ? rmass[i] : mass[type[i]];
      const double *acc = &state[i][State::ACC];
      // the walls move only along their normal: their tangential velocity is zero
      double u[3] = {0.0, 0.0, 0.0}, trial[3] = {0.0, 0.0, 0.0}, F[3];
      for (int k = 0; k < dim; k++) {
        if (k == w.axis) continue;
        u[k] = v[i][k] - 0.5 * dt * acc[k];
        trial[k] = u[k] + dt * f[i][k] / m;
      }
      coulomb_force(friction, w.normal_force[i], m, dt, trial, F);
      // heat = -F . v_end dt, v_end = u + dt/2 (f + F)/m the velocity after the
      // corrector: the kinetic energy that the friction takes from the particle
      double q = 0.0;
      for (int k = 0; k < dim; k++) {
        if (k == w.axis) continue;
        f[i][k] += F[k];
        q -= F[k] * (u[k] + 0.5 * dt * f[i][k] / m);
      }
      denergy[i] += q / m;
      heat += q * dt;
    }
  }
  friction_heat += heat;    // this rank's share, summed for output
}

int FixWallSPHExlo::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (const auto &w : walls) buf[m++] = w.normal_force[i];
  return m;
}

void FixWallSPHExlo::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (auto &w : walls) w.normal_force[list[i]] += buf[m++];
}

/* ---------------------------------------------------------------------- */

void FixWallSPHExlo::end_step_local()
{
  // the work of this step's load, with this step's dt (fix sph/exlo changes it after)
  if (velocity != 0.0) {
    double load = 0.0;
    for (const auto &w : walls) load += w.force[w.axis];
    work += load * velocity * update->dt;
  }
  output_sums_step = -1;
  reflected_now = check_crossing(!bonded);
}

void FixWallSPHExlo::add_step_values(StepReduction &reduction)
{
  reflected_slot = reduction.add_sum(static_cast<double>(reflected_now));
}

void FixWallSPHExlo::take_step_values(const StepReduction &reduction)
{
  const auto global = static_cast<bigint>(reduction.sum(reflected_slot));
  if (global > 0) {
    if (reflected == 0 && comm->me == 0)
      error->warning(FLERR,
                     "fix wall/sph/exlo: {} particle(s) crossed a contact wall at step {} and "
                     "were reflected (first on rank 0: atom {}); the count is f_{}[{}]",
                     global, update->ntimestep, reflected_first, id, walls.size() + 2);
    reflected += global;
  }
  reflected_now = 0;
}

/* ----------------------------------------------------------------------
   a particle behind a wall means the wall failed: stop with its id
------------------------------------------------------------------------- */

int FixWallSPHExlo::check_crossing(bool reflect)
{
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  int local = 0;
  reflected_first = 0;    // (the warning names one of this step's, or none)
  for (std::size_t n = 0; n < walls.size(); n++) {
    const Wall &w = walls[n];
    const double plane = plane_position(w);
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit) || w.side * (x[i][w.axis] - plane) >= 0.0) continue;
      if (!reflect)
        error->one(FLERR,
                   "fix wall/sph/exlo: atom {} is behind wall {} ({} = {:.6g}, plane at {:.6g}) at "
                   "step {}",
                   atom->tag[i], face_name(w), "xyz"[w.axis], x[i][w.axis], plane,
                   update -> ntimestep);
      // a contact wall is impenetrable: a particle that slipped through within one
      // step (its mirror was dropped while it was in tension and moving away) is put
      // back as by a hard reflection, and counted
      x[i][w.axis] = 2.0 * plane - x[i][w.axis];
      v[i][w.axis] = 2.0 * velocity - v[i][w.axis];
      if (local == 0) reflected_first = atom->tag[i];
      local++;
    }
  }
  // this rank's count: fix sph/exlo sums it in the step's reduction (take_step_values)
  return local;
}

/* ----------------------------------------------------------------------
   1..n: force of the material on each wall along its outward normal (a
   compressive load is positive); n+1: work done by the material on the walls;
   n+2: particles put back; n+3: heat generated by the friction
------------------------------------------------------------------------- */

double FixWallSPHExlo::compute_vector(int n)
{
  const int nwalls = static_cast<int>(walls.size());
  if (n == nwalls + 1) return static_cast<double>(reflected);
  // one reduction for all the sums of an output step (thermo asks for them one by one);
  // between runs they are reduced at every call, since a command may change them
  if (output_sums_step != update->ntimestep || update->whichflag == 0) {
    std::vector<double> local;
    for (const auto &w : walls) local.push_back(w.force[w.axis]);
    local.push_back(work);
    local.push_back(friction_heat);
    output_sums.assign(local.size(), 0.0);
    MPI_Allreduce(local.data(), output_sums.data(), local.size(), MPI_DOUBLE, MPI_SUM, world);
    output_sums_step = update->whichflag == 0 ? -1 : update->ntimestep;
  }
  if (n == nwalls) return output_sums[nwalls];
  if (n == nwalls + 2) return output_sums[nwalls + 1];
  return -walls[n].side * output_sums[n];
}

/* ---------------------------------------------------------------------- */

// The first value is minus the number of values that follow. Files written before the
// friction heat was added hold start_time, work and reflected only; their first value,
// a simulation time, is never negative.
void FixWallSPHExlo::write_restart(FILE *fp)
{
  // every rank is here (Modify::write_restart): the shares are summed over them
  double local[2] = {work, friction_heat}, global[2] = {0.0, 0.0};
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  double list[5] = {-4.0, start_time, global[0], static_cast<double>(reflected), global[1]};
  if (comm->me == 0) {
    int size = 5 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 5, fp);
  }
}

void FixWallSPHExlo::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const bool counted = list[0] < 0.0;
  if (counted) list++;
  start_time = list[0];
  // every rank reads the record; the totals count once, on rank 0
  const bool first_rank = comm->me == 0;
  work = first_rank ? list[1] : 0.0;
  reflected = static_cast<bigint>(list[2]);
  friction_heat = (counted && first_rank) ? list[3] : 0.0;
}

/* ----------------------------------------------------------------------
   sph/exlo:mirror_planes: this fix as a source of mirror planes for the pair styles
------------------------------------------------------------------------- */

void *FixWallSPHExlo::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "sph/exlo:mirror_planes") == 0) return static_cast<MirrorSource *>(this);
  // the end of step that fix sph/exlo runs inside its own, with the work on the walls
  if (strcmp(name, "sph/exlo:step_member") == 0) return static_cast<StepMember *>(this);
  // the Coulomb coefficient, which fix sph/exlo's staggered integrator does not support
  if (strcmp(name, "sph/exlo:friction") == 0) return &friction;
  // slip no feeds energy into the material (doc page): the watchdog cannot balance it
  if (strcmp(name, "sph/exlo:energy_consistent") == 0) {
    energy_consistent = noslip ? 0 : 1;
    return &energy_consistent;
  }
  return nullptr;
}
