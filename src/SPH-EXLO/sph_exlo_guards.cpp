/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#include "sph_exlo_guards.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "lattice.h"
#include "modify.h"
#include "update.h"

#include "sph_exlo_args.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

// masses within this factor of rho0 times the volume of a lattice site pass
static constexpr double MASS_TOLERANCE = 2.0;
// without a lattice the spacing is estimated from h (h is 1.2 to 1.5 spacings in
// practice): only masses off by more than this factor are reported, as a warning
static constexpr double MASS_TOLERANCE_NO_LATTICE = 10.0;
static constexpr double H_PER_SPACING = 1.3;

/* ---------------------------------------------------------------------- */

SPHExloGuards::SPHExloGuards(LAMMPS *lmp, const std::string &command) : Pointers(lmp), cmd(command)
{
}

int SPHExloGuards::settings(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  if (key == "cfl_limit") {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " cfl_limit", error);
    cfl_limit = bounded_arg(error, cmd, key, arg[iarg + 1], 0.0, false);
    iarg += 2;
    cfl_warn_only = false;
    if (iarg < narg && (std::string(arg[iarg]) == "warn" || std::string(arg[iarg]) == "error"))
      cfl_warn_only = std::string(arg[iarg++]) == "warn";
    return iarg;
  }
  if (key == "energy_check") {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " energy_check", error);
    energy_tol = bounded_arg(error, cmd, key, arg[iarg + 1], 0.0, false);
    iarg += 2;
    if (iarg < narg && std::string(arg[iarg]) == "every") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, cmd + " energy_check every", error);
      const double n = bounded_arg(error, cmd, "energy_check every", arg[iarg + 1], 1.0, true);
      if (n != std::floor(n) || n > 1.0e9)
        error->all(FLERR, "{}: energy_check every must be a positive integer, got {}", cmd,
                   arg[iarg + 1]);
      energy_every = static_cast<int>(n);
      iarg += 2;
    }
    return iarg;
  }
  return iarg;
}

/* ---------------------------------------------------------------------- */

void SPHExloGuards::init(const MaterialTable &materials, double h, bool adaptive)
{
  // fix deform moves the atoms and the box without the velocity gradient that drives
  // density and stress: the state would stay that of the undeformed body
  for (auto *ifix : modify->get_fix_by_style("^deform"))
    error->all(FLERR,
               "{}: fix {} ({}) changes the positions without the velocity gradient that drives "
               "density and stress, which would stay those of the undeformed body; it is not "
               "supported with {}",
               cmd, ifix->id, ifix->style, cmd);
  if (!adaptive) cfl_warned = false;
  check_masses(materials, h);
}

/* ----------------------------------------------------------------------
   m / (rho0 V_site) per atom type (or per atom with per-atom masses), with V_site
   the volume (area in 2d) of a site of the current lattice. In axisymmetry the
   masses are ring masses 2 pi r rho A and are not checked.
------------------------------------------------------------------------- */

void SPHExloGuards::check_masses(const MaterialTable &materials, double h)
{
  const int dim = domain->dimension;
  const Lattice *lattice = domain->lattice;
  double site = 0.0;
  const bool known = lattice && lattice->style != Lattice::NONE && lattice->style != Lattice::CUSTOM &&
      lattice->nbasis > 0;
  if (known) {
    site = lattice->xlattice * lattice->ylattice / lattice->nbasis;
    if (dim == 3) site *= lattice->zlattice;
  } else {
    site = std::pow(h / H_PER_SPACING, dim);
  }
  const double tolerance = known ? MASS_TOLERANCE : MASS_TOLERANCE_NO_LATTICE;
  auto bad = [&](double m, int type) {
    const double ratio = m / (materials.of_type(type).rho0 * site);
    return !(ratio >= 1.0 / tolerance && ratio <= tolerance);
  };
  auto message = [&](const std::string &what, double m, int type) {
    const Material &mat = materials.of_type(type);
    const std::string where = known
        ? fmt::format("a lattice site of volume {:.6g} (lattice spacing {:.6g})", site,
                      lattice->xlattice)
        : fmt::format("a particle spacing of about h/{} = {:.6g}", H_PER_SPACING, h / H_PER_SPACING);
    return fmt::format("{}: {} is {:.6g}, but material {} (density {:.6g}) on {} needs about "
                       "{:.6g} (rho0 dx^{}{})",
                       cmd, what, m, mat.name, mat.rho0, where, mat.rho0 * site, dim,
                       dim == 2 ? ", per unit thickness in 2d" : "");
  };

  if (!atom->rmass_flag) {
    for (int t = 1; t <= atom->ntypes; t++) {
      if (!bad(atom->mass[t], t)) continue;
      const std::string text = message(fmt::format("the mass of atom type {}", t), atom->mass[t], t);
      if (known) error->all(FLERR, text);
      if (comm->me == 0) error->warning(FLERR, text);
    }
    return;
  }
  // ring masses of the axisymmetric style: no lattice volume to compare with
  if (utils::strmatch(force->pair_style, "^sph/exlo/rz")) return;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!bad(atom->rmass[i], atom->type[i])) continue;
    const std::string text = message(fmt::format("the mass of atom {}", atom->tag[i]),
                                     atom->rmass[i], atom->type[i]);
    if (known) error->one(FLERR, text);
    error->warning(FLERR, text);
    break;
  }
}

/* ---------------------------------------------------------------------- */

void SPHExloGuards::start_run(double total_energy)
{
  energy_start = total_energy;
}

/* ----------------------------------------------------------------------
   with a fixed time step the stable step is still computed every step: a step
   above cfl_limit times it makes the explicit integrator unstable, and the run
   would go on with a wrong answer
------------------------------------------------------------------------- */

void SPHExloGuards::check_time_step(double dt, double stable, tagint tag)
{
  const double courant = dt / stable;
  if (!(courant > cfl_limit)) return;
  const std::string text = fmt::format(
      "{}: the fixed time step {:.6g} is {:.3g} times the stable step {:.6g} of atom {} at step "
      "{} (above cfl_limit {}): the explicit integration is unstable; use a smaller timestep or "
      "the cfl keyword",
      cmd, dt, courant, stable, tag, update->ntimestep, cfl_limit);
  if (!cfl_warn_only) error->all(FLERR, text);
  if (!cfl_warned && comm->me == 0) error->warning(FLERR, text + " (warned once)");
  cfl_warned = true;
}

/* ----------------------------------------------------------------------
   total energy (kinetic, internal, contact) against its value at the start of
   the run, relative to that value
------------------------------------------------------------------------- */

bool SPHExloGuards::energy_due() const
{
  return energy_tol > 0.0 && update->ntimestep % energy_every == 0;
}

void SPHExloGuards::check_energy(double total_energy)
{
  const double scale = std::fabs(energy_start);
  const double drift = total_energy - energy_start;
  if (std::fabs(drift) <= energy_tol * scale) return;
  error->all(FLERR,
             "{}: total energy {:.9g} at step {} differs from {:.9g} at the start of the run by "
             "{:.3g} (relative), above energy_check {}",
             cmd, total_energy, update->ntimestep, energy_start,
             scale > 0.0 ? drift / scale : HUGE_VAL, energy_tol);
}
