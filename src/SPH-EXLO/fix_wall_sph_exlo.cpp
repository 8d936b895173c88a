/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// fix wall/sph/exlo: rigid planar walls made of reflected ghost particles. The fix
// only describes the planes; pair sph/exlo creates the mirror images inside its
// neighbour loop (so mirrors of LAMMPS ghost atoms come for free) and accumulates
// the reaction force on each wall here.

#include "fix_wall_sph_exlo.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include "sph_exlo_args.h"
#include "sph_exlo_interface.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHExlo_NS;

static const char *const FACES[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

/* ---------------------------------------------------------------------- */

FixWallSPHExlo::FixWallSPHExlo(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), velocity(0.0), noslip(0), bonded(0), start_time(0.0), work(0.0), reflected(0)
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
    } else {
      error->all(FLERR, "{}: unknown keyword {}", cmd, key);
    }
    iarg += 2;
  }
  if (walls.empty()) error->all(FLERR, "{}: no wall given (use xlo, xhi, ylo, yhi, zlo, zhi)", cmd);

  for (const auto &w : walls)
    if (domain->periodicity[w.axis])
      error->all(FLERR, "{}: a wall normal to a periodic dimension is not allowed", cmd);

  restart_global = 1;
  vector_flag = 1;
  size_vector = walls.size() + 2;
  global_freq = 1;
  extvector = 1;
  start_time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

/* ---------------------------------------------------------------------- */

int FixWallSPHExlo::setmask()
{
  return END_OF_STEP;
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
                 FACES[2 * w.axis + (w.side > 0 ? 0 : 1)], "xyz"[w.axis]);
}

void FixWallSPHExlo::setup(int /*vflag*/)
{
  // an atom behind a wall before the run is an input error
  check_crossing(false);
  if (update->ntimestep == 0) check_placement();
}

/* ----------------------------------------------------------------------
   at the start of a simulation the outer layer of particles should be half a
   particle spacing dp from a wall, so that its mirror layer continues the
   lattice. A particle closer than dp/4 has its mirror within dp/2 of it: the
   wall runs through a particle layer and compresses it.
------------------------------------------------------------------------- */

void FixWallSPHExlo::check_placement()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const double shift = velocity * (current_time() - start_time);
  int dim = 0;
  const auto *materials =
      static_cast<const MaterialTable *>(force->pair->extract("sph/exlo:materials", dim));
  for (const auto &w : walls) {
    const double plane = w.origin + shift;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double dp = particle_spacing(i, materials->of_type(atom->type[i]).rho0);
      const double d = w.side * (x[i][w.axis] - plane);
      if (d < 0.25 * dp)
        error->one(FLERR,
                   "fix wall/sph/exlo: atom {} is {:.6g} from wall {} at {} = {:.6g}, less than a "
                   "quarter of its particle spacing {:.6g}: the wall runs through a particle "
                   "layer; place it half a spacing outside the outer layer",
                   atom->tag[i], d, FACES[2 * w.axis + (w.side > 0 ? 0 : 1)], "xyz"[w.axis], plane,
                   dp);
    }
  }
}

// (m / rho0)^(1/d), with the ring mass m = 2 pi r rho0 A in axisymmetry
double FixWallSPHExlo::particle_spacing(int i, double rho0) const
{
  const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
  if (utils::strmatch(force->pair_style, "^sph/exlo/rz"))
    return std::sqrt(m / (2.0 * M_PI * atom->x[i][0] * rho0));
  return std::pow(m / rho0, 1.0 / domain->dimension);
}

/* ---------------------------------------------------------------------- */

double FixWallSPHExlo::current_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

void FixWallSPHExlo::append_planes(std::vector<MirrorPlane> &planes)
{
  const double shift = velocity * (current_time() - start_time);
  for (auto &w : walls) {
    for (double &c : w.force) c = 0.0;
    MirrorPlane p;
    p.axis = w.axis;
    p.side = w.side;
    p.position = w.origin + shift;
    p.velocity = velocity;
    p.noslip = noslip != 0;
    p.bonded = bonded != 0;
    p.force = w.force;
    planes.push_back(p);
  }
}

/* ---------------------------------------------------------------------- */

void FixWallSPHExlo::end_of_step()
{
  if (velocity != 0.0) {
    double local = 0.0, global = 0.0;
    for (const auto &w : walls) local += w.force[w.axis];
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
    work += global * velocity * update->dt;
  }
  check_crossing(!bonded);
}

/* ----------------------------------------------------------------------
   a particle behind a wall means the wall failed: stop with its id
------------------------------------------------------------------------- */

void FixWallSPHExlo::check_crossing(bool reflect)
{
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const double shift = velocity * (current_time() - start_time);
  int local = 0;
  tagint first = 0;
  for (std::size_t n = 0; n < walls.size(); n++) {
    const Wall &w = walls[n];
    const double plane = w.origin + shift;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit) || w.side * (x[i][w.axis] - plane) >= 0.0) continue;
      if (!reflect)
        error->one(FLERR,
                   "fix wall/sph/exlo: atom {} is behind wall {} ({} = {:.6g}, plane at {:.6g}) at "
                   "step {}",
                   atom->tag[i], FACES[2 * w.axis + (w.side > 0 ? 0 : 1)], "xyz"[w.axis],
                   x[i][w.axis], plane, update->ntimestep);
      // a contact wall is impenetrable: a particle that slipped through within one
      // step (its mirror was dropped while it was in tension and moving away) is put
      // back as by a hard reflection, and counted
      x[i][w.axis] = 2.0 * plane - x[i][w.axis];
      v[i][w.axis] = 2.0 * velocity - v[i][w.axis];
      if (local == 0) first = atom->tag[i];
      local++;
    }
  }
  int global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_SUM, world);
  if (global > 0) {
    if (reflected == 0 && comm->me == 0)
      error->warning(FLERR,
                     "fix wall/sph/exlo: {} particle(s) crossed a contact wall at step {} and "
                     "were reflected (first on rank 0: atom {}); the count is f_{}[{}]",
                     global, update->ntimestep, first, id, walls.size() + 2);
    reflected += global;
  }
}

/* ----------------------------------------------------------------------
   1..n: force of the material on each wall along its outward normal (a
   compressive load is positive); n+1: work done by the material on the walls
------------------------------------------------------------------------- */

double FixWallSPHExlo::compute_vector(int n)
{
  if (n == static_cast<int>(walls.size())) return work;
  if (n == static_cast<int>(walls.size()) + 1) return static_cast<double>(reflected);
  const Wall &w = walls[n];
  double local = w.force[w.axis], global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
  return -w.side * global;
}

/* ---------------------------------------------------------------------- */

void FixWallSPHExlo::write_restart(FILE *fp)
{
  double list[3] = {start_time, work, static_cast<double>(reflected)};
  if (comm->me == 0) {
    int size = 3 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

void FixWallSPHExlo::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  start_time = list[0];
  work = list[1];
  reflected = static_cast<bigint>(list[2]);
}

/* ----------------------------------------------------------------------
   sph/exlo:mirror_planes: this fix as a source of mirror planes for the pair styles
------------------------------------------------------------------------- */

void *FixWallSPHExlo::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "sph/exlo:mirror_planes") == 0) return static_cast<MirrorSource *>(this);
  return nullptr;
}
