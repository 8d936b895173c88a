/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Contact between bodies for pair style sph/exlo (keyword contact): a class owned by
// the pair style, created by the keyword.
//
// A body is the set of atoms of one atom type or of one molecule ID. The SPH sums
// (density, stress, viscosity, velocity gradient, XSPH, gradient correction, wall
// mirrors) couple only atoms of the same body. Rather than testing every pair in the
// SPH loops, the neighbours of each atom are reordered once per neighbour list build,
// same body first (a stable partition, so the sums keep their order); the loops stop
// at the count of same-body neighbours and this pass takes the rest. Without the
// keyword nothing changes, not even a test per pair.
//
// Two particles of different bodies push each other apart with the Hertz contact
// force of two elastic spheres (Hertz 1882, J. reine angew. Math. 92, 156; Johnson
// 1985, Contact Mechanics, Cambridge Univ. Press), in the form of the particle contact
// of LAMMPS' MACHDYN package, pair smd/hertz (Ganzenmueller 2015, CMAME 286, 87):
//
//   F = 16/15 K* sqrt(R*) delta^(3/2),   U = 2/5 F delta,   delta = r_i + r_j - |x_i - x_j|
//
// where r_i = dp_i / 2 is half the particle spacing dp_i = (m_i/rho0_i)^(1/d), so that
// the surfaces of two bodies touch when their outermost particles are one spacing
// apart, R* = r_i r_j/(r_i + r_j), and 16/15 K* = 4/3 E* is the Hertz modulus of
// smd/hertz (E* for a Poisson ratio of 1/4) with K* = 2 K_i K_j/(K_i + K_j): with
// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j the two materials act as springs in
// series, and two equal materials give K* = K, the modulus of smd/hertz. K is the
// bulk modulus rho0 c^2 of the EOS at the reference state (rho0, e = 0), so nothing
// is to be tuned; the keyword stiffness scales it.
//
// Why this law. The force is zero for delta <= 0 and repulsive otherwise, so bodies
// separate freely without tension; it derives from the potential U, so the contact
// conserves energy (U is reported by fix sph/exlo and as the pair energy); its
// stiffness is set by the materials, and because the particle overlap that carries a
// contact stress sigma is delta/dp = (15/8 sigma/K)^(2/3) (the force on a particle
// face of area dp^2), the interpenetration stays below 7 % of the spacing up to
// sigma = 0.01 K. Its tangent stiffness k = 3/2 F/delta grows only as
// delta^(1/2) and is bounded by its value at full overlap (delta = r_i + r_j), so the
// contact frequency omega = sqrt(k/m_reduced) never exceeds omega_max = 1.26 c0/dp
// (two equal particles, c0 = sqrt(K/rho0)) times sqrt(stiffness). The bound, not the
// frequency of the current overlap, goes into the adaptive time step of fix sph/exlo
// for every atom within the kernel support 2h of another body, as a signal speed
// h omega_max, i.e. dt <= cfl/omega_max: a contact that starts or stiffens within the
// step cannot outrun the step, and the velocity-Verlet-like predictor-corrector
// stays stable (omega dt <= cfl < 2) for any stiffness factor. With the default
// stiffness h omega_max = 1.5 c0 (h = 1.2 dp) is below the elastic signal speed of
// a compressed solid, so contact rarely shortens the step.
//
// In 2d plane strain the particles are columns of unit thickness and forces are per
// unit thickness: the force of the spheres is divided by the mean spacing r_i + r_j,
// i.e. each column is a row of spheres of diameter dp, so the overlap at a given
// contact stress is the same as in 3d.
//
// Friction (sub-keyword friction mu): an overlapping pair also gets the Coulomb force of
// sph_exlo_friction.h against the tangential part (normal to x_ij) of its relative
// velocity, bounded by mu F: the force that stops the relative tangential motion within
// the step for the reduced mass m_i m_j/(m_i + m_j), capped on the cone. The velocity
// is that of the next displacement of the predictor-corrector, u = v - dt/2 a_old (v
// the predicted velocity, a_old the acceleration stored at the last step; fix sph/exlo
// sends it to the ghost atoms when friction is on). The stop uses only the velocities:
// other tangential forces on the pair (a push, the stress in the bodies) are not
// balanced within the step, so under a sustained tangential load below the cone a pair
// slips at the speed at which the friction force m u/dt equals the load, load dt/m per
// pair, instead of sticking exactly. The friction work is heat: each particle of the
// pair gets half of it as internal energy, so the energy of fix sph/exlo is conserved.
//
// The pass uses the half neighbour list of the SPH loops (cutoff 2h >= r_i + r_j),
// with newton on or off like the rest; it keeps no state (bodies are atom types or
// molecule IDs, both in restart files) and needs no communication beyond the forces.

#include "sph_exlo_contact.h"
#include "pair_sph_exlo_scatter.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include "sph_exlo_args.h"
#include "sph_exlo_friction.h"
#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_state.h"

#include <cmath>
#include <utility>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

/* ----------------------------------------------------------------------
   contact type|molecule [stiffness s] [friction mu]: returns the index of the
   next keyword
------------------------------------------------------------------------- */

SPHExloContact::SPHExloContact(LAMMPS *lmp, Pair *owner) : Pointers(lmp), pair(owner) {}

int SPHExloContact::settings(int narg, char **arg, int iarg)
{
  const std::string cmd = "pair_style sph/exlo contact";
  if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd, error);
  const std::string value = arg[iarg + 1];
  if (value == "type") {
    contact_body = CONTACT_TYPE;
  } else if (value == "molecule") {
    if (!atom->molecule_flag)
      error->all(FLERR,
                 "{}: molecule needs an atom style with molecule IDs (e.g. atom_style bond or "
                 "molecular), but atom_style is {}",
                 cmd, atom->atom_style);
    contact_body = CONTACT_MOLECULE;
  } else {
    error->all(FLERR, "{}: body must be type or molecule, got {}", cmd, value);
  }
  iarg += 2;
  contact_stiffness = 1.0;
  contact_friction = 0.0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key != "stiffness" && key != "friction") break;
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " " + key, error);
    if (key == "stiffness") {
      contact_stiffness = numeric_arg(error, cmd, key, arg[iarg + 1]);
      if (!(contact_stiffness > 0.0))
        error->all(FLERR, "{}: stiffness must be > 0, got {}", cmd, arg[iarg + 1]);
    } else {
      contact_friction = bounded_arg(error, cmd, key, arg[iarg + 1], 0.0, true);
    }
    iarg += 2;
  }
  return iarg;
}

/* ----------------------------------------------------------------------
   per-type contact radius and per-type-pair stiffness from the materials
------------------------------------------------------------------------- */

void SPHExloContact::init(const MaterialTable &materials, double h)
{
  partition_build = -1;    // reorder the next neighbour list in any case
  support_sq = 4.0 * h * h;
  contact_radius.clear();
  contact_k.clear();
  contact_wmax.clear();
  const std::string cmd = "pair_style sph/exlo contact";
  if (contact_body == CONTACT_MOLECULE && !atom->molecule_flag)
    error->all(FLERR, "{}: molecule needs an atom style with molecule IDs, but atom_style is {}",
               cmd, atom->atom_style);
  if (atom->rmass_flag)
    error->all(FLERR,
               "{} needs per-type masses (the contact radius is half the spacing "
               "(m/rho0)^(1/d) of each type)",
               cmd);

  const int n = atom->ntypes;
  const int dim = domain->dimension;
  std::vector<double> bulk(n + 1, 0.0);
  contact_radius.assign(n + 1, 0.0);
  for (int t = 1; t <= n; t++) {
    const Material &mat = materials.of_type(t);
    bulk[t] = mat.rho0 * mat.eos->sound_speed_sq(mat.rho0, 0.0);
    if (!(bulk[t] > 0.0))
      error->all(FLERR,
                 "{}: material {} (atom type {}) has no bulk modulus at its reference "
                 "state",
                 cmd, mat.name, t);
    contact_radius[t] = 0.5 * reference_spacing(atom->mass[t], mat.rho0, dim);
    // the contact must be found in the neighbour list of the SPH sums (cutoff 2h)
    if (2.0 * contact_radius[t] > 2.0 * h)
      error->all(FLERR,
                 "{}: the particle spacing {} of atom type {} is larger than the kernel "
                 "support 2h = {}",
                 cmd, 2.0 * contact_radius[t], t, 2.0 * h);
  }
  contact_k.assign((n + 1) * (n + 1), 0.0);
  contact_wmax.assign((n + 1) * (n + 1), 0.0);
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++) {
      const int ij = i * (n + 1) + j;
      contact_k[ij] =
          contact_stiffness * 16.0 / 15.0 * 2.0 * bulk[i] * bulk[j] / (bulk[i] + bulk[j]);
      // tangent stiffness 3/2 F/delta at full overlap delta = rc, on the reduced mass
      const double rc = contact_radius[i] + contact_radius[j];
      const double rstar = contact_radius[i] * contact_radius[j] / rc;
      double kmax = 1.5 * contact_k[ij] * std::sqrt(rstar * rc);
      if (dim == 2) kmax /= rc;
      const double mi = atom->mass[i], mj = atom->mass[j];
      contact_wmax[ij] = std::sqrt(kmax * (mi + mj) / (mi * mj));
    }
}

/* ----------------------------------------------------------------------
   before every evaluation: body stays nullptr without contact; with contact the
   neighbour list is reordered if it was rebuilt since the last evaluation
------------------------------------------------------------------------- */

void SPHExloContact::prepare(NeighList *list)
{
  contact_energy_local = 0.0;
  friction_heat_local = 0.0;
  if (neighbor->ncalls != partition_build || list != partition_list) partition_neighbours(list);
}

/* ----------------------------------------------------------------------
   body id of every local and ghost atom (types and molecule IDs of ghosts are
   set by LAMMPS at each re-neighbouring, together with the list), and each
   neighbour list reordered in place: same body first, in their original order
------------------------------------------------------------------------- */

void SPHExloContact::partition_neighbours(NeighList *list)
{
  const int nall = atom->nlocal + atom->nghost;
  body_ids.resize(nall);
  if (contact_body == CONTACT_TYPE)
    for (int i = 0; i < nall; i++) body_ids[i] = atom->type[i];
  else
    for (int i = 0; i < nall; i++) body_ids[i] = atom->molecule[i];
  same_body_count.assign(atom->nlocal, 0);

  const auto [inum, ilist, numneigh, firstneigh] = neighbour_arrays(list);
  std::vector<int> others;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int nsame = 0;
    others.clear();
    for (int jj = 0; jj < jnum; jj++) {
      if (body_ids[jlist[jj] & NEIGHMASK] == body_ids[i])
        jlist[nsame++] = jlist[jj];    // nsame <= jj: nothing unread is overwritten
      else
        others.push_back(jlist[jj]);
    }
    for (std::size_t k = 0; k < others.size(); k++) jlist[nsame + k] = others[k];
    same_body_count[i] = nsame;
  }
  partition_build = neighbor->ncalls;
  partition_list = list;
}

/* ----------------------------------------------------------------------
   what a contact pair adds to one of its atoms: force, the support count, the bound
   on the contact frequency (a maximum), the friction heat rate, and for atom i of the
   pair its share of the contact energy and the friction heat (summed over the atoms
   afterwards). In place, or in a record of a thread (pair_sph_exlo_scatter.h).
------------------------------------------------------------------------- */

namespace {
struct ContactShare {
  double *f, *support, *omega, *denergy, *energy, *heat;
};
struct ContactRows {
  double **f;
  double *support, *omega, *denergy, *energy, *heat;
  static constexpr int WIDTH = 8;
  int record_width() const { return WIDTH; }
  ContactShare own(int i) const
  {
    return {f[i], &support[i], &omega[i], &denergy[i], &energy[i], &heat[i]};
  }
  ContactShare in_record(double *row) const
  {
    return {row, row + 3, row + 4, row + 5, row + 6, row + 7};
  }
  void add_record(int i, const double *row) const
  {
    for (int k = 0; k < 3; k++) f[i][k] += row[k];
    support[i] += row[3];
    if (row[4] > omega[i]) omega[i] = row[4];
    denergy[i] += row[5];
    energy[i] += row[6];
    heat[i] += row[7];
  }
};
}    // namespace

/* ----------------------------------------------------------------------
   the contact forces between particles of different bodies, on nthreads threads
   (one where the pair style tallies per pair); returns how many ran
------------------------------------------------------------------------- */

int SPHExloContact::compute(NeighList *list, int nthreads, double *support_count, double **state,
                            double *denergy)
{
  double **x = atom->x;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const int ntp1 = atom->ntypes + 1;
  const bool plane = domain->dimension == 2;
  const bool per_pair = pair->evflag &&
      (pair->eflag_atom || pair->vflag_atom || (pair->vflag_global && !pair->fdotr_is_set()));
  // per local and ghost atom; the ghosts' values of omega, energy and heat are not used
  contact_omega.assign(nall, 0.0);
  energy_share.assign(nall, 0.0);
  heat_share.assign(nall, 0.0);
  const ContactRows rows{atom->f, support_count,       contact_omega.data(),
                         denergy, energy_share.data(), heat_share.data()};
  const int *numneigh = list->numneigh;
  const int *own_body = same_body_count.data();
  // the neighbours of other bodies follow those of i's own body
  auto other_bodies = [numneigh, own_body](int i) {
    return std::pair<int, int>(own_body[i], numneigh[i]);
  };
  auto start = [](int, const ContactShare &) {
  };
  auto pair_of = [&](int i, int j, const ContactShare &to_i, const ContactShare &to_j,
                     bool share_j) {
    const int itype = type[i], jtype = type[j];
    const double ri = contact_radius[itype];
    const double rc = ri + contact_radius[jtype];
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (rsq >= support_sq) return;
    // a particle this close to another body is not isolated: it is in or near contact
    *to_i.support += 1.0;
    *to_j.support += 1.0;
    // near another body: the time step must resolve the stiffest contact it may reach
    const double w = contact_wmax[itype * ntp1 + jtype];
    if (w > *to_i.omega) *to_i.omega = w;
    if (w > *to_j.omega) *to_j.omega = w;
    if (rsq >= rc * rc) return;

    const double r = std::sqrt(rsq);
    const double delta = rc - r;
    const double rstar = ri * contact_radius[jtype] / rc;
    double fmag = contact_k[itype * ntp1 + jtype] * std::sqrt(rstar * delta) * delta;
    if (plane) fmag /= rc;    // per unit thickness: a row of spheres of diameter rc
    const double u = 0.4 * fmag * delta;
    // coincident particles have no direction to be pushed apart along
    const double fpair = r > 0.0 ? fmag / r : 0.0;

    to_i.f[0] += dx * fpair;
    to_i.f[1] += dy * fpair;
    to_i.f[2] += dz * fpair;
    if (share_j) {
      to_j.f[0] -= dx * fpair;
      to_j.f[1] -= dy * fpair;
      to_j.f[2] -= dz * fpair;
      *to_i.energy += u;
    } else {
      *to_i.energy += 0.5 * u;    // the rank that owns j counts the other half
    }
    if (per_pair) pair->ev_tally(i, j, nlocal, newton_pair, u, 0.0, fpair, dx, dy, dz);
    if (contact_friction > 0.0 && r > 0.0) {
      const double del[3] = {dx, dy, dz};
      add_friction(i, j, del, r, fmag, state, to_i, to_j, share_j);
    }
  };
  // a tally pair by pair (per-atom energy or virial, a virial not from f . r: ev_tally)
  // runs on one thread; the global energy is the sum of the atoms' shares
  const int ran = scatter_half_list(atom, newton_pair, list, per_pair ? 1 : nthreads, records, rows,
                                    other_bodies, start, pair_of);
  contact_energy_local = 0.0;
  friction_heat_local = 0.0;
  for (int i = 0; i < nlocal; i++) {
    contact_energy_local += energy_share[i];
    friction_heat_local += heat_share[i];
  }
  if (pair->eflag_global && !per_pair) pair->eng_vdwl += contact_energy_local;
  return ran;
}

/* ----------------------------------------------------------------------
   Coulomb friction of the overlapping pair i, j with the normal force fmag
   along del = x_i - x_j, |del| = r (see the top of the file), into the shares
   of i and (share_j) of j
------------------------------------------------------------------------- */

template <class Share>
void SPHExloContact::add_friction(int i, int j, const double *del, double r, double fmag,
                                  double **state, const Share &to_i, const Share &to_j,
                                  bool share_j) const
{
  double **v = atom->v;
  const double dt = update->dt;
  const double mi = atom->mass[atom->type[i]], mj = atom->mass[atom->type[j]];
  const double *ai = &state[i][State::ACC], *aj = &state[j][State::ACC];

  // tangential relative velocity of the next displacement
  double w[3], dv[3];
  double wn = 0.0;
  for (int k = 0; k < 3; k++) {
    w[k] = (v[i][k] - 0.5 * dt * ai[k]) - (v[j][k] - 0.5 * dt * aj[k]);
    dv[k] = v[i][k] - v[j][k];
    wn += w[k] * del[k] / r;
  }
  for (int k = 0; k < 3; k++) w[k] -= wn * del[k] / r;
  double F[3];
  coulomb_force(contact_friction, fmag, mi * mj / (mi + mj), dt, w, F);

  // heat: the work of the pair's friction forces at the predicted velocities,
  // half to each particle
  const double q = -(F[0] * dv[0] + F[1] * dv[1] + F[2] * dv[2]);
  for (int k = 0; k < 3; k++) to_i.f[k] += F[k];
  *to_i.denergy += 0.5 * q / mi;
  if (share_j) {
    for (int k = 0; k < 3; k++) to_j.f[k] -= F[k];
    *to_j.denergy += 0.5 * q / mj;
    *to_i.heat += q;
  } else {
    *to_i.heat += 0.5 * q;    // the rank that owns j counts the other half
  }
  // (the global virial of the pair style, from f . r, includes these forces; per-atom
  // virials do not)
}
