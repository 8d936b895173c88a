/* ----------------------------------------------------------------------
   SPH-EXLO: plugin entry point, registers every style of the package
------------------------------------------------------------------------- */

#include "sph_exlo_lammpsplugin.h"

#include "compute_sph_exlo_atom.h"
#include "fix_sph_exlo.h"
#include "fix_wall_sph_exlo.h"
#include "lammps.h"
#include "pair_sph_exlo.h"
#include "pair_sph_exlo_rz.h"

#ifndef SPHEXLO_VERSION
#define SPHEXLO_VERSION "unknown"
#endif
#ifndef SPHEXLO_LAMMPS_VERSION
#error "SPHEXLO_LAMMPS_VERSION (the LAMMPS version compiled against) must be set by the build"
#endif

using namespace LAMMPS_NS;

static void *pair_sph_exlo_creator(void *lmp)
{
  return new PairSPHExlo(static_cast<LAMMPS *>(lmp));
}

static void *pair_sph_exlo_rz_creator(void *lmp)
{
  return new PairSPHExloRZ(static_cast<LAMMPS *>(lmp));
}

static void *fix_sph_exlo_creator(void *lmp, int narg, char **arg)
{
  return new FixSPHExlo(static_cast<LAMMPS *>(lmp), narg, arg);
}

static void *fix_wall_sph_exlo_creator(void *lmp, int narg, char **arg)
{
  return new FixWallSPHExlo(static_cast<LAMMPS *>(lmp), narg, arg);
}

static void *compute_sph_exlo_atom_creator(void *lmp, int narg, char **arg)
{
  return new ComputeSPHExloAtom(static_cast<LAMMPS *>(lmp), narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);

  lammpsplugin_t plugin;
  // the LAMMPS version the plugin was compiled against (set by CMake, in LAMMPS's own
  // "4 Feb 2025" form): the loader compares it with the host's and says so if they differ
  plugin.version = SPHEXLO_LAMMPS_VERSION;
  plugin.author = "SPH-EXLO developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "sph/exlo";
  plugin.info = "SPH-EXLO solid-mechanics SPH pair style v" SPHEXLO_VERSION;
  plugin.creator.v1 = &pair_sph_exlo_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "pair";
  plugin.name = "sph/exlo/rz";
  plugin.info = "SPH-EXLO axisymmetric (r-z) solid-mechanics SPH pair style v" SPHEXLO_VERSION;
  plugin.creator.v1 = &pair_sph_exlo_rz_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/exlo";
  plugin.info = "SPH-EXLO state and time integration fix v" SPHEXLO_VERSION;
  plugin.creator.v2 = &fix_sph_exlo_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/sph/exlo";
  plugin.info = "SPH-EXLO rigid walls of reflected ghost particles v" SPHEXLO_VERSION;
  plugin.creator.v2 = &fix_wall_sph_exlo_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/exlo/atom";
  plugin.info = "SPH-EXLO per-atom field compute v" SPHEXLO_VERSION;
  plugin.creator.v2 = &compute_sph_exlo_atom_creator;
  (*register_plugin)(&plugin, lmp);
}
