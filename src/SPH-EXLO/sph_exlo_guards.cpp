/* ----------------------------------------------------------------------
   SPH-EXLO: run guards of fix sph/exlo
------------------------------------------------------------------------- */

// Each guard turns an input or a run that would end with rc 0 and a wrong answer into a
// LAMMPS error (or a warning) naming the command, the atom, the step and the value.

#include "sph_exlo_guards.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "lattice.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include "sph_exlo_args.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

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
    if (std::string(arg[iarg + 1]) == "off") {
      energy_mode = ENERGY_OFF;
      return iarg + 2;
    }
    energy_tol = bounded_arg(error, cmd, key, arg[iarg + 1], 0.0, false);
    energy_mode = ENERGY_ERROR;
    iarg += 2;
    if (iarg < narg && (std::string(arg[iarg]) == "warn" || std::string(arg[iarg]) == "error"))
      energy_mode = std::string(arg[iarg++]) == "warn" ? ENERGY_WARN : ENERGY_ERROR;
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

void SPHExloGuards::init(int groupbit, bool energy_integrated)
{
  energy_active = energy_mode != ENERGY_OFF;
  if (energy_mode == ENERGY_DEFAULT) {
    const std::string reason = unaccounted_work(groupbit, energy_integrated);
    if (!reason.empty()) {
      energy_active = false;
      if (comm->me == 0)
        utils::logmesg(lmp, "{}: the energy watchdog is off: {} (energy_check tol sets it on)\n",
                       cmd, reason);
    }
  }
  // fix deform moves the atoms and the box without the velocity gradient that drives
  // density and stress: the state would stay that of the undeformed body
  for (auto *ifix : modify->get_fix_by_style("^deform"))
    error->all(FLERR,
               "{}: fix {} ({}) changes the positions without the velocity gradient that drives "
               "density and stress, which would stay those of the undeformed body; it is not "
               "supported with {}",
               cmd, ifix->id, ifix->style, cmd);
}

/* ----------------------------------------------------------------------
   the volume a particle stands for, as a multiple f of dx^d (dx the distance to the
   nearest neighbour): the volume per site of the lattice over its nearest-neighbour
   distance to the power d. If the lattice of the input (the lattice command) has the
   measured spacing as its nearest-neighbour distance (within 2 %, default orientation,
   where xlattice is the lattice constant a), the atoms are taken to be on it:
     sc a^3 / a^3 = 1, bcc (a^3/2) / (a sqrt(3)/2)^3 = 0.770, fcc and hcp 1/sqrt(2) =
     0.707, diamond (a^3/8) / (a sqrt(3)/4)^3 = 1.540; sq and sq2 1, hex sqrt(3)/2.
   Returns 0 if no lattice matches.
------------------------------------------------------------------------- */

double SPHExloGuards::lattice_packing(double dx, std::string &name) const
{
  const Lattice *lattice = domain->lattice;
  if (!lattice) return 0.0;
  const double a = lattice->xlattice;
  struct Packing {
    int style;
    const char *name;
    double nearest;    // nearest-neighbour distance / a
    double factor;     // site volume / nearest^d
  };
  static const Packing PACKINGS[] = {
      {Lattice::SC, "sc", 1.0, 1.0},
      {Lattice::BCC, "bcc", 0.8660254037844386, 0.7698003589195010},
      {Lattice::FCC, "fcc", 0.7071067811865476, 0.7071067811865476},
      {Lattice::HCP, "hcp", 1.0, 0.7071067811865476},
      {Lattice::DIAMOND, "diamond", 0.4330127018922193, 1.5396007178390020},
      {Lattice::SQ, "sq", 1.0, 1.0},
      {Lattice::SQ2, "sq2", 0.7071067811865476, 1.0},
      {Lattice::HEX, "hex", 1.0, 0.8660254037844386}};
  for (const auto &p : PACKINGS)
    if (p.style == lattice->style && std::fabs(dx / (p.nearest * a) - 1.0) < 0.02) {
      name = fmt::format("the {} lattice of spacing {:.6g}", p.name, a);
      return p.factor;
    }
  return 0.0;
}

/* ----------------------------------------------------------------------
   m / (rho0 V) per atom type, with V the volume a particle stands for: f dx^d, with
   dx the distance of each atom to its nearest neighbour in the reference
   configuration and f the packing of the lattice the atoms are on (lattice_packing),
   averaged geometrically over the atoms of the type. In axisymmetry the masses are
   ring masses 2 pi r rho0 f dx^2.

   Tolerance. On an identified lattice V is exact, and a mass given as rho0 V to the
   digits of rho0 and a passes within 2 %; beyond that it warns, and beyond 25 % it
   stops (1.5x, 1.9x, 0.6x rho0 dx^3, or rho0 a^3 on a bcc lattice, twice its site
   mass, all used to pass). Without an identified lattice (a data file, a custom or
   rotated lattice) f is between 0.707 (fcc, hcp) and 1 (sc): it warns outside 0.64 to
   1.1 and stops outside 0.5 to 2.

   The check is about the set-up: does the mass match rho0 times the volume a particle
   stands for? Only the undeformed body has that volume as its spacing; a restarted
   Taylor bar at 700 steps has nearest-neighbour distances 0.77 dx near the wall,
   while every particle keeps its mass. So the volumes measured at the first set-up
   are kept (restart record of the fix) and a continued run checks the masses, which
   a mass command may have changed, against them; a body read with a deformed state
   and no such record (data file) is not measured at all.
------------------------------------------------------------------------- */

void SPHExloGuards::check_masses(const MaterialTable &materials, const double *nearest,
                                 const std::vector<int> &evolved)
{
  if (!nearest) return;
  const int dim = domain->dimension;
  const int ntypes = atom->ntypes;
  int flag_dim = 0;
  const auto *axisymmetric =
      static_cast<const int *>(force->pair->extract("sph/exlo:axisymmetric", flag_dim));
  const bool rings = axisymmetric && *axisymmetric;
  if (static_cast<int>(reference.size()) != ntypes + 1) reference.resize(ntypes + 1);
  // per type: sum of log(m / rho0), sum of log V/f, sum of log dx, count of measured
  // atoms, then sum of log(m / rho0) and count over all atoms
  constexpr int N = 6;
  std::vector<double> local(N * (ntypes + 1), 0.0), global(N * (ntypes + 1), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    const double log_m = std::log(m / materials.of_type(t).rho0);
    local[N * t + 4] += log_m;
    local[N * t + 5] += 1.0;
    const double dx = nearest[i];
    if (!(dx > 0.0 && std::isfinite(dx))) continue;    // no neighbour within 2h
    const double volume = particle_volume(dx, dim, rings ? atom->x[i][0] : 0.0);
    local[N * t] += log_m;
    local[N * t + 1] += std::log(volume);
    local[N * t + 2] += std::log(dx);
    local[N * t + 3] += 1.0;
  }
  MPI_Allreduce(local.data(), global.data(), local.size(), MPI_DOUBLE, MPI_SUM, world);
  for (int t = 1; t <= ntypes; t++) {
    const double *g = &global[N * t];
    MassReference &ref = reference[t];
    const Material &mat = materials.of_type(t);
    if (ref.count > 0.0) {
      // continued run: the masses of all atoms against the stored reference volume
      if (g[5] == 0.0) continue;
      report_mass(mat, t, std::exp(g[4] / g[5] - ref.log_volume), ref, rings);
      continue;
    }
    if (g[3] == 0.0) continue;
    if (t < static_cast<int>(evolved.size()) && evolved[t]) {
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "{}: masses of atom type {} not checked: its atoms were read with a "
                       "deformed state (d_sph_* properties or an older restart file) and their "
                       "spacing is not that of the reference configuration\n",
                       cmd, t);
      continue;
    }
    ref.log_dx = g[2] / g[3];
    std::string lattice_name;
    const double packing = lattice_packing(std::exp(ref.log_dx), lattice_name);
    ref.on_lattice = packing > 0.0 ? 1.0 : 0.0;
    ref.log_volume = g[1] / g[3] + (packing > 0.0 ? std::log(packing) : 0.0);
    ref.count = g[3];
    report_mass(mat, t, std::exp(g[0] / g[3] - ref.log_volume), ref, rings);
  }
  reference_checked = true;
}

void SPHExloGuards::report_mass(const Material &mat, int t, double ratio, const MassReference &ref,
                                bool rings) const
{
  const bool lattice = ref.on_lattice != 0.0;
  const double warn_lo = lattice ? 0.98 : 0.64, warn_hi = lattice ? 1.02 : 1.1;
  const double stop_lo = lattice ? 0.8 : 0.5, stop_hi = lattice ? 1.25 : 2.0;
  if (ratio >= warn_lo && ratio <= warn_hi) return;
  const bool stop = !(ratio >= stop_lo && ratio <= stop_hi);
  const int dim = domain->dimension;
  const double dx = std::exp(ref.log_dx);
  const double volume = std::exp(ref.log_volume);    // mean site volume (ring: per r)
  const std::string where = lattice
      ? fmt::format("on its lattice (nearest-neighbour distance {:.6g}, volume per particle "
                    "{:.6g}{})",
                    dx, rings ? volume / (2.0 * M_PI) : volume, rings ? " per unit r and 2 pi" : "")
      : fmt::format("at the particle spacing dx = {:.6g} (mean distance to the nearest neighbour "
                    "in the reference configuration; no lattice command matches it, so the volume "
                    "per particle is taken as dx^{} within the range of sc to fcc packing)",
                    dx, dim);
  const std::string needed = rings
      ? fmt::format("ring masses 2 pi r rho0 A")
      : fmt::format("about {:.6g} (rho0 times the volume per particle{})", mat.rho0 * volume,
                    dim == 2 ? ", per unit thickness in 2d" : "");
  const std::string bounds = fmt::format("{} {} to {}", stop ? "accepted are" : "expected are",
                                         stop ? stop_lo : warn_lo, stop ? stop_hi : warn_hi);
  const std::string text = atom->rmass
      ? fmt::format("{}: the masses of atom type {} are {:.4g} times what material {} (density "
                    "{:.6g}) {} needs {} ({})",
                    cmd, t, ratio, mat.name, mat.rho0, where, needed, bounds)
      : fmt::format("{}: the mass of atom type {} is {:.6g}, {:.4g} times what material {} "
                    "(density {:.6g}) {} needs {} ({})",
                    cmd, t, atom->mass[t], ratio, mat.name, mat.rho0, where, needed, bounds);
  if (stop) error->all(FLERR, text);
  if (comm->me == 0) error->warning(FLERR, text);
}

/* ----------------------------------------------------------------------
   restart record of the reference volumes: checked flag, ntypes, then per type
   log volume, log spacing, count, on a lattice
------------------------------------------------------------------------- */

std::vector<double> SPHExloGuards::pack_mass_reference() const
{
  std::vector<double> list{reference_checked ? 1.0 : 0.0, static_cast<double>(atom->ntypes)};
  for (int t = 1; t <= atom->ntypes; t++) {
    const MassReference ref = t < static_cast<int>(reference.size()) ? reference[t]
                                                                     : MassReference();
    list.insert(list.end(), {ref.log_volume, ref.log_dx, ref.count, ref.on_lattice});
  }
  return list;
}

bool SPHExloGuards::unpack_mass_reference(const double *list, int n)
{
  if (n < 2) return false;
  const int ntypes = static_cast<int>(list[1]);
  if (ntypes < 0 || n < 2 + 4 * ntypes) return false;
  reference_checked = list[0] != 0.0;
  reference.assign(std::max(ntypes, atom->ntypes) + 1, MassReference());
  for (int t = 1; t <= ntypes; t++)
    reference[t] = {list[4 * t - 2], list[4 * t - 1], list[4 * t], list[4 * t + 1]};
  return true;
}

/* ----------------------------------------------------------------------
   the default watchdog balances what this package knows: kinetic, internal and
   contact energy of fix sph/exlo and the work on the walls of fix wall/sph/exlo
   (friction heat is part of the internal energy). Another style that adds or
   removes energy (a force, a thermostat, a second integrator, atoms inserted or
   deleted) would make it cry wolf: then it is off, and says why.
------------------------------------------------------------------------- */

std::string SPHExloGuards::unaccounted_work(int groupbit, bool energy_integrated) const
{
  if (!energy_integrated) return "the internal energy is not integrated (energy no)";
  // atoms outside the group still exchange forces with those inside
  const int *mask = atom->mask;
  int outside = 0, any_outside = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(mask[i] & groupbit)) outside = 1;
  MPI_Allreduce(&outside, &any_outside, 1, MPI_INT, MPI_MAX, world);
  if (any_outside) return "some atoms are not in the group of " + cmd;
  // masks of the fix callbacks that can change positions, velocities, forces or the
  // number of atoms
  constexpr int WORKING = FixConst::INITIAL_INTEGRATE | FixConst::POST_INTEGRATE |
      FixConst::POST_FORCE | FixConst::FINAL_INTEGRATE | FixConst::PRE_EXCHANGE;
  // styles known to balance (enforce2d zeroes the z forces, which the 2-D integration
  // does not read), and styles that change velocities at the end of a step
  static const char *const KNOWN[] = {"sph/exlo", "wall/sph/exlo", "enforce2d"};
  static const char *const RESCALING[] = {"momentum", "heat",   "ehex",
                                          "temp/",    "press/", "recenter"};
  for (auto *ifix : modify->get_fix_list()) {
    const std::string style = utils::strip_style_suffix(ifix->style, lmp);
    int dim = 0;
    const auto *consistent = static_cast<int *>(ifix->extract("sph/exlo:energy_consistent", dim));
    if (consistent && !*consistent)
      return fmt::format("fix {} ({}) is not energy consistent (slip no)", ifix->id, style);
    if (std::find(std::begin(KNOWN), std::end(KNOWN), style) != std::end(KNOWN)) continue;
    bool rescales = false;
    for (const char *prefix : RESCALING)
      rescales = rescales || utils::strmatch(style, std::string("^") + prefix);
    if (rescales || (modify->get_fix_mask(ifix) & WORKING))
      return fmt::format("fix {} ({}) does work it cannot account for", ifix->id, style);
  }
  return "";
}

void SPHExloGuards::start_run(const EnergyTerms &terms, double floor)
{
  energy_start = terms;
  energy_floor = floor;
  cfl_warned = false;       // the time-step warning comes once per run
  energy_warned = false;    // and so does the energy warning
  energy_largest = 0.0;
  energy_largest_step = update->ntimestep;
  integration_largest = 0.0;
  integration_largest_step = update->ntimestep;
  energy_checks = 0;
}

void SPHExloGuards::end_run() const
{
  if (!energy_active || energy_checks == 0 || comm->me != 0) return;
  // the integration error is that of the predictor-corrector; the staggered integrator
  // has none
  const std::string integration = integration_largest == 0.0
      ? std::string()
      : fmt::format("; largest integration error {:+.3e} at step {}", integration_largest,
                    integration_largest_step);
  utils::logmesg(lmp, "{}: energy watchdog: largest drift of the balance {:+.3e} at step {}{}\n",
                 cmd, energy_largest, energy_largest_step, integration);
}

bool SPHExloGuards::energy_due(bigint step) const
{
  return energy_active && step > update->firststep && step % energy_every == 0;
}

/* ----------------------------------------------------------------------
   the balance (kinetic + internal + contact + work on the walls) against its value
   at the start of the run, relative to the larger of that energy and the work on
   the walls (a body at rest pushed by a moving wall gets all its energy from it),
   and never to less than energy_floor. Bounds of the default (warn 5 %, stop 25 %):
   the examples and tests close within 0.8 % (taylor-2d, doc/src/extremes.rst has
   the table), the unstable runs of issue 23 drift by +112 % to +411 %; a 5 % drift
   is six times the worst sound run, and 25 % of the energy gained or lost without a
   cause leaves no result worth keeping.
------------------------------------------------------------------------- */

static constexpr double DEFAULT_WARN = 0.05;
static constexpr double DEFAULT_STOP = 0.25;

void SPHExloGuards::check_energy(const EnergyTerms &terms, bigint step)
{
  if (!energy_active || step <= update->firststep) return;
  const double start = energy_start.balance();
  const double scale = std::max(
      {std::fabs(start), std::fabs(terms.wall_work - energy_start.wall_work), energy_floor});
  if (!(scale > 0.0)) return;
  const double drift = (terms.balance() - start) / scale;
  const double integration = (terms.integration - energy_start.integration) / scale;
  energy_checks++;
  if (!(std::fabs(drift) <= std::fabs(energy_largest))) {
    energy_largest = drift;
    energy_largest_step = step;
  }
  if (!(std::fabs(integration) <= std::fabs(integration_largest))) {
    integration_largest = integration;
    integration_largest_step = step;
  }
  const double warn_at = energy_mode == ENERGY_DEFAULT ? DEFAULT_WARN : energy_tol;
  const double stop_at = energy_mode == ENERGY_DEFAULT ? DEFAULT_STOP
      : energy_mode == ENERGY_ERROR                    ? energy_tol
                                                       : HUGE_VAL;
  // the balance is conserved by the energy update; what the kicks gave beyond the
  // evaluations' heating is the predictor-corrector's own error, which an amplified
  // undamped mode makes grow
  const bool by_integration = !(std::fabs(integration) <= std::fabs(drift));
  const double measure = by_integration ? integration : drift;
  if (std::fabs(measure) <= warn_at && std::isfinite(measure)) return;
  const bool stop = !(std::fabs(measure) <= stop_at);
  const std::string bound = energy_mode == ENERGY_DEFAULT
      ? fmt::format("the watchdog's {} ({} {}; energy_check tol sets the bound, energy_check off "
                    "switches it off)",
                    stop ? "stop bound" : "warning bound", stop ? DEFAULT_STOP : DEFAULT_WARN,
                    stop ? "of the reference" : "of the reference")
      : fmt::format("energy_check {}", energy_tol);
  const std::string text = by_integration
      ? fmt::format(
            "{}: the integration error of the energy reached {:+.3g} (relative to {:.6g}) at step "
            "{}, above {}: the kicks of the predictor-corrector gave {:.6g} of kinetic energy that "
            "the heating rates of the force evaluations did not take, the energy update took it "
            "from the internal energy (kinetic {:.6g}, internal {:.6g}). An error that grows like "
            "this is an undamped mode the predictor-corrector amplifies (no viscosity, or one too "
            "weak for the flow): a viscosity that damps it, a smaller cfl or integrator staggered",
            cmd, integration, scale, step, bound, terms.integration - energy_start.integration,
            terms.kinetic, terms.internal)
      : fmt::format(
            "{}: the energy balance drifted by {:+.3g} (relative to {:.6g}) at step {}, above {}: "
            "kinetic {:.6g}, internal {:.6g}, contact {:.6g}, work on the walls {:.6g}; at the "
            "start of the run kinetic {:.6g}, internal {:.6g}, contact {:.6g}, work on the walls "
            "{:.6g}. "
            "Energy appearing or vanishing without a cause is a sign of an unstable step (cfl, "
            "timestep), a viscosity too weak for the impact, or particles passing each other",
            cmd, drift, scale, step, bound, terms.kinetic, terms.internal, terms.contact,
            terms.wall_work, energy_start.kinetic, energy_start.internal, energy_start.contact,
            energy_start.wall_work);
  if (stop) error->all(FLERR, text);
  if (!energy_warned && comm->me == 0) error->warning(FLERR, text + " (warned once per run)");
  energy_warned = true;
}

/* ----------------------------------------------------------------------
   with a fixed time step the stable step is still computed every step: a step
   above the stable Courant number of the viscosity model (or cfl_limit) makes the
   explicit integrator unstable, and the run would go on with a wrong answer. The
   adaptive step is limited by the same number (fix sph/exlo warns about a cfl above
   it), so both paths use one value, STABLE_CFL of sph_exlo_viscosity.h.
------------------------------------------------------------------------- */

void SPHExloGuards::set_stable_courant(double courant, const std::string &viscosity)
{
  stable_courant = courant;
  viscosity_name = viscosity;
}

void SPHExloGuards::check_time_step(double dt, double unit_courant_step,
                                    const std::function<tagint()> &limiting_atom)
{
  const double courant = dt / unit_courant_step;
  const double limit = cfl_limit > 0.0 ? cfl_limit : stable_courant;
  // the condition is the same on every rank (dt and the step are global), so the
  // collective that names the atom is made by all or none, and only for a message
  if (!(courant > limit) || (cfl_warn_only && cfl_warned)) return;
  const tagint tag = limiting_atom();
  const std::string which = cfl_limit > 0.0
      ? fmt::format("cfl_limit {}", cfl_limit)
      : fmt::format("{}, the Courant number stable with the viscosity {}", stable_courant,
                    viscosity_name);
  const std::string text = fmt::format(
      "{}: the fixed time step {:.6g} is a Courant number {:.4f} (dt signal / h) at atom {} at "
      "step {}, above {}: the explicit integration is unstable; use a timestep below {:.6g} or "
      "the cfl keyword",
      cmd, dt, courant, tag, update->ntimestep, which, limit * unit_courant_step);
  if (!cfl_warn_only) error->all(FLERR, text);
  if (!cfl_warned && comm->me == 0) error->warning(FLERR, text + " (warned once)");
  cfl_warned = true;
}
