/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Pair style sph/exlo/rz: axisymmetric solid SPH in the meridian plane (x = r, y = z).
//
// Every particle is a ring of mass m = 2 pi r rho A (A its meridional area) and the
// planar density is eta = 2 pi r rho. Without swirl, the momentum equation of the
// solid, rho dv/dt = div sigma, written in the meridian plane reads
//   eta dv/dt = div_2D(tau) - 2 pi sigma_tt e_r,   tau = 2 pi r sigma_2D,
// (Petschek & Libersky 1993, J. Comput. Phys. 109, 76; Brookshaw 2003, ANZIAM J. 44,
// C114; Omang, Borve & Trulsen 2006, J. Comput. Phys. 213, 391), a planar SPH problem
// with density eta. Its symmetric SPH form, with tau/eta^2 = sigma/(rho eta), is
//   dv_i/dt = sum_j m_j (B_i + B_j - Pi_ij I) . grad_i W_ij - sigma_tt,i k_i / rho_i e_r
//   B = sigma/(rho eta),  k_i = 1/r_i (hoop exact) or its kernel estimate (hoop kernel)
// with the 2-D kernel. The velocity gradient carries the same weights,
//   L_2D,i = 1/eta_i sum_j m_j (v_j - v_i) x grad_i W_ij,   L_tt = k_i v_r,i,
// and the density and energy follow from the full 3-D strain rate,
//   drho_i/dt = -rho_i tr L,   de_i/dt = sigma_i : D_i / rho_i + viscous heating,
// so that, between real particles, the kinetic energy lost by the stress forces (hoop
// term included) is exactly the internal energy gained and axial momentum is conserved.
//
// Viscosity: Monaghan's Pi with the planar density, Pi_ij = (-alpha c mu + beta mu^2) /
// eta_bar, so that m_j Pi_ij ~ A_j Pi^3D rho_bar: in the meridian plane it is the plane
// strain viscosity of pair sph/exlo.
//
// Axis: the support of a particle near r = 0 is completed by images of its neighbours
// (and of itself) at -r. For the image the planar density is continued as an odd
// function, eta(-r) = -eta(r), like 2 pi r rho itself: the image of j enters the sums
// with mass -m_j, planar density -eta_j, velocity (-v_r, v_z) and stress R sigma R (R the
// reflection), i.e. its own bracket sigma/(rho eta) times its mass keeps the sign of
// that of j. Then sum_j m_j grad W, the kernel estimate of grad eta, and eta v_r,
// eta v_z stay smooth through the axis, and the divergence of tau and the velocity
// gradient are as accurate at the axis as inside. An even continuation (image mass
// +m_j) makes the estimate of grad eta vanish at r = 0 instead of being 2 pi rho, so a
// uniformly compressed body would not be in equilibrium next to the axis. The price:
// an image is no antisymmetric partner, so the image terms conserve energy and axial
// momentum only to the accuracy of the kernel sums. (The conservative alternative,
// weight -m_j on the image's own bracket as well, leaves sum_j m_j/eta_j grad W, which
// vanishes on a full lattice, of order 1/h next to the axis: a uniform stress would
// push there.) The viscosity and XSPH terms use the positive area weights m_j/eta_j of
// the image, so they stay dissipative. Walls normal to z (fix wall/sph/exlo ylo/yhi)
// add their mirror images, and the mirrors of the axis images, so a particle at the
// corner of the axis and an anvil has a full support as well.

#include "pair_sph_exlo_rz.h"
#include "pair_sph_exlo_scatter.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "update.h"

#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_state.h"
#include "sph_exlo_tensor.h"

#include <cmath>
#include <string>
#include <variant>
#include <vector>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

static constexpr double TWO_PI = 6.28318530717958647692;

/* ---------------------------------------------------------------------- */

PairSPHExloRZ::PairSPHExloRZ(LAMMPS *lmp) :
    PairSPHExlo(lmp), hoop_form(HOOP_EXACT), axis_dt(1), nmax_rz(0), kappa(nullptr), eta(nullptr)
{
  axisymmetric = 1;
  // the axis r = 0 reflects like a fixed free-slip plane that never lets go
  axis_plane.axis = 0;
  axis_plane.side = 1;
  axis_plane.position = 0.0;
  axis_plane.velocity = 0.0;
  axis_plane.noslip = false;
  axis_plane.bonded = true;
}

PairSPHExloRZ::~PairSPHExloRZ()
{
  if (copymode) return;
  memory->destroy(kappa);
  memory->destroy(eta);
}

/* ----------------------------------------------------------------------
   pair_style sph/exlo/rz h keyword value ...
   the keywords kernel, viscosity, alpha, beta, eta, tension and isolated of
   sph/exlo, plus hoop exact|kernel and axis_dt yes|no
------------------------------------------------------------------------- */

void PairSPHExloRZ::settings(int narg, char **arg)
{
  const std::string cmd = "pair_style sph/exlo/rz";
  if (narg < 1) utils::missing_cmd_args(FLERR, cmd, error);
  hoop_form = HOOP_EXACT;
  axis_dt = 1;

  // keep the keywords the Cartesian parser knows and that this style supports, and
  // take out those of this style
  std::vector<char *> base_args = {arg[0]};
  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "kernel" || key == "viscosity" || key == "alpha" || key == "beta" || key == "eta" ||
        key == "tension" || key == "isolated") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " " + key, error);
      base_args.push_back(arg[iarg]);
      base_args.push_back(arg[iarg + 1]);
    } else if (key == "hoop") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " hoop", error);
      const std::string value = arg[iarg + 1];
      if (value == "exact")
        hoop_form = HOOP_EXACT;
      else if (value == "kernel")
        hoop_form = HOOP_KERNEL;
      else
        error->all(FLERR, "{}: hoop must be exact or kernel, got {}", cmd, value);
    } else if (key == "axis_dt") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " axis_dt", error);
      axis_dt = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "density" || key == "momentum" || key == "correction" ||
               key == "artificial_stress" || key == "contact") {
      error->all(
          FLERR,
          "{}: keyword {} of pair_style sph/exlo is not available in axisymmetry "
          "(supported: kernel, viscosity, alpha, beta, eta, tension, isolated, hoop, axis_dt)",
          cmd, key);
    } else {
      error->all(FLERR, "{}: unknown keyword {}", cmd, key);
    }
    iarg += 2;
  }
  PairSPHExlo::settings(static_cast<int>(base_args.size()), base_args.data());
}

/* ---------------------------------------------------------------------- */

void PairSPHExloRZ::init_style()
{
  const std::string cmd = "pair_style sph/exlo/rz";
  if (domain->dimension != 2)
    error->all(FLERR, "{} requires dimension 2 (x = r, y = z), got dimension {}", cmd,
               domain->dimension);
  if (!atom->rmass_flag)
    error->all(FLERR,
               "{} requires per-atom masses (ring masses 2 pi r rho A): use an atom style "
               "with rmass or fix property/atom rmass, and set them with the set command",
               cmd);
  if (domain->xperiodic) error->all(FLERR, "{}: x is the radius and cannot be periodic", cmd);
  PairSPHExlo::init_style();

  // the axis r = 0 is a property of the coordinates, handled here; a wall normal to x
  // would be a plane of mirror symmetry, which is not one in axisymmetry
  std::vector<MirrorPlane> planes;
  for (auto *source : mirror_sources) source->append_planes(planes);
  for (const auto &p : planes)
    if (p.axis == 0)
      error->all(FLERR,
                 "{}: fix wall/sph/exlo {} is not allowed (the axis r = 0 is handled by the "
                 "pair style; only walls normal to z, ylo and yhi)",
                 cmd, p.side > 0 ? "xlo" : "xhi");
}

/* ---------------------------------------------------------------------- */

void PairSPHExloRZ::grow_rz_arrays()
{
  if (atom->nmax <= nmax_rz) return;
  nmax_rz = atom->nmax;
  memory->destroy(kappa);
  memory->destroy(eta);
  memory->create(kappa, nmax_rz, "sph/exlo/rz:kappa");
  memory->create(eta, nmax_rz, "sph/exlo/rz:eta");
}

// the sums of the base class and the hoop factor (sph_exlo_pair_sums.h)
void PairSPHExloRZ::bind_sums()
{
  grow_rz_arrays();
  PairSPHExlo::bind_sums();
  sum_storage[SUM_HOOP] = kappa;
}

/* ---------------------------------------------------------------------- */

void PairSPHExloRZ::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  begin_evaluation();

  // an atom on or behind the axis has no ring: stop with its id before 1/r is used
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(x[i][0] > 0.0))
      error->one(FLERR,
                 "pair_style sph/exlo/rz: atom {} is at r = x = {:.6g} at step {}; every "
                 "particle must stay at r > 0",
                 atom->tag[i], x[i][0], update->ntimestep);

  // fix property/atom rmass without "ghost yes" leaves the ghosts' masses at zero
  const double *rmass = atom->rmass;
  const int nall = atom->nlocal + atom->nghost;
  // (checked by each rank on its own ghosts: no collective at every evaluation)
  for (int i = atom->nlocal; i < nall; i++)
    if (!(rmass[i] > 0.0))
      error->one(FLERR,
                 "pair_style sph/exlo/rz: ghost atoms have no mass; with fix property/atom "
                 "rmass add 'ghost yes' (ghost of atom {})",
                 atom->tag[i]);

  if (update->setupflag) check_positions();
  prepare_atoms();
  // the loops specialised on the kernel and on XSPH (the velocity gradient is always
  // needed: the density rate follows from its trace)
  evaluation_sums = sum_layout(true, xsph_on ? TERM_STRENGTH | TERM_XSPH : TERM_STRENGTH);
  with_kernel_type(kern.type, [&](auto k) {
    constexpr KernelType K = decltype(k)::value;
    std::visit(
        [&](const auto &visc) {
          if (xsph_on) {
            real_pairs_rz<K, TERM_STRENGTH | TERM_XSPH>(visc);
            image_pairs<K, TERM_STRENGTH | TERM_XSPH>(visc);
          } else {
            real_pairs_rz<K, TERM_STRENGTH>(visc);
            image_pairs<K, TERM_STRENGTH>(visc);
          }
        },
        viscosity);
  });
  if (force->newton_pair) comm->reverse_comm(this, reverse_size());
  finish_rates_rz();

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   density, pressure, sound speed, planar density eta and B = sigma/(rho eta) of
   every atom, zeroed sums
------------------------------------------------------------------------- */

void PairSPHExloRZ::prepare_atoms()
{
  double **x = atom->x;
  const int nall = atom->nlocal + atom->nghost;

  for (int i = 0; i < nall; i++) {
    start_sums(i);
    const double rho = density[i];
    eta[i] = TWO_PI * x[i][0] * rho;
    // sigma_rho2 holds B = sigma/(rho eta) here (in-plane components only)
    const double inv = 1.0 / (rho * TWO_PI * x[i][0] * rho);
    const double *S = &state[i][State::S];
    sigma_rho2[i][XX] = (S[XX] - pressure[i]) * inv;
    sigma_rho2[i][YY] = (S[YY] - pressure[i]) * inv;
    sigma_rho2[i][XY] = S[XY] * inv;
  }
}

/* ---------------------------------------------------------------------- */

PairSide PairSPHExloRZ::side_rz(int j) const
{
  return {atom->x[j],    atom->v[j], eta[j],  csound[j],
          sigma_rho2[j], 0.0,        nullptr, &state[j][State::VGRAD]};
}

/* ----------------------------------------------------------------------
   the pairs of real (owned and LAMMPS ghost) atoms
------------------------------------------------------------------------- */

template <KernelType K, int TERMS, class Viscosity>
void PairSPHExloRZ::real_pairs_rz(const Viscosity &visc)
{
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cutoff_sq = 4.0 * kern.h * kern.h;
  const bool tally = per_pair_tally();

  auto pair = [&](int i, int j, const AtomSums &to_i, const AtomSums &to_j, bool share_j) {
    const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], 0.0};
    const double rsq = del[0] * del[0] + del[1] * del[1];
    if (rsq >= cutoff_sq) return;
    PairRates r;
    pair_interaction<Axisymmetric, TERMS, Viscosity, K>(kern, visc, side_rz(i), side_rz(j), del,
                                                        rsq, 1.0, 0.0, 0, r);
    const double mi = rmass[i], mj = rmass[j];
    const double mm = mi * mj;
    double fi[3] = {0.0, 0.0, 0.0};
    add_pair_side<Axisymmetric, TERMS>(to_i, true, {mj, mj}, mm, del, r, fi);
    // for j: grad_j W_ji = -g and v_j - v_i = -dv, so the products are the same
    if (share_j) add_pair_side<Axisymmetric, TERMS>(to_j, false, {mi, mi}, mm, del, r, fi);
    if (tally)
      ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fi[0], fi[1], 0.0, del[0], del[1], 0.0);
  };
  // a tally of the virial or of per-atom quantities pair by pair runs on one thread (the
  // pair energy is zero: its global tally adds nothing)
  const auto no_start = [](int, const AtomSums &) {
  };
  scatter_pairs(ScatterSums{this, sum_layout(true, TERMS)}, !tally, no_start, pair);
  if (!tally) last_loop_threads = loop_threads();    // extract("sph/exlo:loop_threads")
}

/* ----------------------------------------------------------------------
   what the image of atom j (across the axis and/or a wall normal to z) induces
   in atom ia. The image's mass has the sign -1 across the axis, where eta is
   continued as an odd function: m' (B_a + B'_b) with m' = sign m_b and
   B'_b = sign R B_b R / (rho eta), i.e. the image's own bracket keeps the
   positive weight m_b and the one of a changes sign with m'. A contact wall
   forms the pair with the image only when it holds both ia and j.
------------------------------------------------------------------------- */

template <KernelType K, int TERMS, class Viscosity>
void PairSPHExloRZ::one_sided(int ia, int j, const Image &img, const Viscosity &visc,
                              double buf[3][6])
{
  double **x = atom->x;
  double **v = atom->v;
  double *xm = buf[0], *vm = buf[1], *Bm = buf[2];
  // the image: the wall's reflection, then the axis's, each a MirrorPlane
  // (sph_exlo_mirror.h; the axis is the plane r = 0 with free slip). What the
  // Axisymmetric pair reads is in the meridian plane: x, y, and B_xx, B_yy, B_xy.
  double Lm[9];
  xm[0] = x[j][0];
  xm[1] = x[j][1];
  xm[2] = 0.0;
  vm[0] = v[j][0];
  vm[1] = v[j][1];
  vm[2] = 0.0;
  for (int k = 0; k < 6; k++) Bm[k] = 0.0;
  Bm[XX] = sigma_rho2[j][XX];
  Bm[YY] = sigma_rho2[j][YY];
  Bm[XY] = sigma_rho2[j][XY];
  const double *L = state[j] + State::VGRAD;
  for (int k = 0; k < 9; k++) Lm[k] = 0.0;
  if (Viscosity::NEEDS_GRADIENT)
    for (int a = 0; a < 2; a++)
      for (int c = 0; c < 2; c++) Lm[3 * a + c] = L[3 * a + c];
  auto reflect = [&](const MirrorPlane &plane) {
    double t[9];
    plane.mirror_position(xm, t);
    for (int k = 0; k < 3; k++) xm[k] = t[k];
    plane.mirror_velocity(vm, t);
    for (int k = 0; k < 3; k++) vm[k] = t[k];
    plane.mirror_stress(Bm, t);
    for (int k = 0; k < 6; k++) Bm[k] = t[k];
    if (Viscosity::NEEDS_GRADIENT) {
      plane.mirror_gradient(Lm, t);
      for (int k = 0; k < 9; k++) Lm[k] = t[k];
    }
  };
  if (img.wall) {
    const MirrorPlane &w = *img.wall;
    // formed when the wall holds both particles (sph_exlo_mirror.h)
    if (!w.holds(pressure[j], &state[j][State::S], v[j]) ||
        !w.holds(pressure[ia], &state[ia][State::S], v[ia]))
      return;
    reflect(w);
  }
  if (img.axis) reflect(axis_plane);
  const double sign = img.axis ? -1.0 : 1.0;
  const double del[3] = {x[ia][0] - xm[0], x[ia][1] - xm[1], 0.0};
  const double rsq = del[0] * del[0] + del[1] * del[1];
  if (rsq >= 4.0 * kern.h * kern.h) return;
  const PairSide b = {xm, vm, eta[j], csound[j], Bm, 0.0, nullptr, Lm};
  PairRates r;
  pair_interaction<Axisymmetric, TERMS, Viscosity, K>(kern, visc, side_rz(ia), b, del, rsq, sign,
                                                      0.0, 0, r);
  // the image's mass carries the sign in the velocity gradient, where it weighs the
  // bracket of ia; the image receives nothing
  const double mb = atom->rmass[j];
  double fi[3] = {0.0, 0.0, 0.0};
  add_pair_side<Axisymmetric, TERMS>(own_sums(ia), true, {mb, sign * mb}, atom->rmass[ia] * mb, del,
                                     r, fi);
  if (img.wall) img.wall->tally(ia, fi);
}

/* ----------------------------------------------------------------------
   images across the axis, the walls normal to z and both. An image of j is within
   reach of i only if j itself is (both lie on the same side of every plane), so the
   neighbour list supplies every pair; the self-images of i come on top.
------------------------------------------------------------------------- */

template <KernelType K, int TERMS, class Viscosity>
void PairSPHExloRZ::image_pairs(const Viscosity &visc)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double support = kern.support();

  std::vector<Image> images;
  images.push_back({nullptr, true});
  for (const auto &w : walls) {
    images.push_back({&w, false});
    images.push_back({&w, true});
  }
  auto near = [&](const Image &img, int k) {
    if (img.axis && x[k][0] >= support) return false;
    if (img.wall && img.wall->distance(x[k]) >= support) return false;
    return true;
  };

  const auto [inum, ilist, numneigh, firstneigh] = neighbour_arrays(list);
  double buf[3][6];
  auto sweep = [&](const Image &img, const auto &model) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      if (!near(img, i)) continue;
      one_sided<K, TERMS>(i, i, img, model, buf);
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (!near(img, j)) continue;
        one_sided<K, TERMS>(i, j, img, model, buf);
        if (newton_pair || j < nlocal) one_sided<K, TERMS>(j, i, img, model, buf);
      }
    }
  };
  // the axis is a line of symmetry of a smooth flow; a wall takes the model's wall term
  // (sph_exlo_viscosity.h), also for the images across both
  for (const auto &img : images) {
    if (img.wall)
      sweep(img, visc.wall());
    else
      sweep(img, visc);
  }
}

/* ----------------------------------------------------------------------
   per-atom completion: L from the sums, hoop strain rate and force, density rate,
   deviatoric stress rate and stress power
------------------------------------------------------------------------- */

void PairSPHExloRZ::finish_rates_rz()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;

  for (int i = 0; i < nlocal; i++) {
    check_isolated(i);
    const Material &mat = material(type[i]);
    const double rhoi = density[i];
    const double inv_eta = 1.0 / (TWO_PI * x[i][0] * rhoi);
    const double k = (hoop_form == HOOP_KERNEL) ? kappa[i] : 1.0 / x[i][0];
    double L[3][3] = {{vgrad[i][0] * inv_eta, vgrad[i][1] * inv_eta, 0.0},
                      {vgrad[i][3] * inv_eta, vgrad[i][4] * inv_eta, 0.0},
                      {0.0, 0.0, k * v[i][0]}};
    for (int n = 0; n < 9; n++) vgrad[i][n] = L[n / 3][n % 3];
    const double trace = L[0][0] + L[1][1] + L[2][2];
    drho[i] = -rhoi * trace;

    // hoop force -sigma_tt k / rho e_r with sigma_tt = -p + S_tt (the zz slot)
    const double *Si = &state[i][State::S];
    f[i][0] += rmass[i] * (pressure[i] - Si[ZZ]) * k / rhoi;

    // stress power sigma : D / rho; the viscous heating is already in denergy
    denergy[i] -= pressure[i] * trace / rhoi;
    if (mat.strength->has_deviator()) {
      double d[6];
      strain_rate(L, d);
      denergy[i] += contract(Si, d) / rhoi;
    }

    // A ring of radius r has a hoop stiffness of its own: its radial oscillation has
    // the frequency c_L / r, higher than any in-plane mode when r < h (c_L/r = 2.4 c_L/h
    // for the innermost column at r = dx/2, h = 1.2 dx). The time step of fix sph/exlo
    // is cfl h / (c_L + ...) (sph_exlo_timestep.h); with the sound speed of the rates
    // raised so that its c_L becomes c_L h / r, the step resolves that oscillation as it
    // resolves the in-plane ones. Without it, inviscid runs grow an oscillation of the
    // innermost rings (the predictor-corrector amplifies undamped modes by
    // (omega dt)^4 / 8 per step). csound is not used again in this evaluation.
    const double r = x[i][0];
    if (axis_dt && r < kern.h) {
      const double shear_term = 4.0 * mat.strength->shear_modulus() / (3.0 * rhoi);
      const double scale = kern.h / r;
      const double cl2 = (csound[i] * csound[i] + shear_term) * scale * scale;
      csound[i] = std::sqrt(cl2 - shear_term);
    }
    viscous_signal[i] = viscous_signal_of(csound[i], mu_max[i]);
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHExloRZ::memory_usage()
{
  return PairSPHExlo::memory_usage() + 2.0 * nmax_rz * sizeof(double);
}
