/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// compute sph/exlo/atom: selected per-atom SPH fields of the state of fix sph/exlo, as
// its stress update left them (pressure and sound speed included); stresses are the
// total Cauchy stress sigma = -p I + S.

#include "compute_sph_exlo_atom.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include "sph_exlo_state.h"
#include "sph_exlo_tensor.h"
#include "sph_exlo_timestep.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

namespace {
struct FieldName {
  const char *name;
  int field;
};
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPHExloAtom::ComputeSPHExloAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vector(nullptr), array(nullptr), fix(nullptr),
    materials(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute sph/exlo/atom", error);

  static const FieldName table[] = {{"rho", RHO}, {"p", PRESSURE},   {"e", ENERGY},  {"sxx", SXX},
                                    {"syy", SYY}, {"szz", SZZ},      {"sxy", SXY},   {"sxz", SXZ},
                                    {"syz", SYZ}, {"seqv", SEQV},    {"epsp", EPSP}, {"cs", CS},
                                    {"cl", CL},   {"damage", DAMAGE}};

  for (int iarg = 3; iarg < narg; iarg++) {
    int found = -1;
    for (const auto &entry : table)
      if (strcmp(arg[iarg], entry.name) == 0) found = entry.field;
    if (found < 0)
      error->all(FLERR,
                 "compute sph/exlo/atom: unknown field {} (known: rho p e sxx syy szz sxy sxz "
                 "syz seqv epsp cs cl damage)",
                 arg[iarg]);
    fields.push_back(found);
  }

  peratom_flag = 1;
  size_peratom_cols = (fields.size() == 1) ? 0 : fields.size();
}

/* ---------------------------------------------------------------------- */

ComputeSPHExloAtom::~ComputeSPHExloAtom()
{
  memory->destroy(vector);
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHExloAtom::init()
{
  auto fixes = modify->get_fix_by_style("^sph/exlo$");
  if (fixes.size() != 1) error->all(FLERR, "compute sph/exlo/atom requires fix sph/exlo");
  fix = fixes[0];
  int dim = 0;
  materials = force->pair
      ? static_cast<const MaterialTable *>(force->pair->extract("sph/exlo:materials", dim))
      : nullptr;
  if (!materials) error->all(FLERR, "compute sph/exlo/atom requires pair_style sph/exlo");
}

/* ---------------------------------------------------------------------- */

double ComputeSPHExloAtom::value(int field, int i) const
{
  const double *s = fix->array_atom[i];
  const double *S = s + State::S;
  const double rho = s[State::RHO];
  const double p = s[State::PRESSURE];

  switch (field) {
    case RHO:
      return rho;
    case ENERGY:
      return s[State::ENERGY];
    case EPSP:
      return s[State::EPSP];
    case DAMAGE:
      return s[State::DAMAGE];
    case SEQV:
      return von_mises(S);
    case SXY:
    case SXZ:
    case SYZ:
      return S[XY + (field - SXY)];
    case CS:
      return s[State::SOUND_SPEED];
    case CL:
      return longitudinal_speed(s[State::SOUND_SPEED],
                                materials->of_type(atom->type[i]).strength->shear_modulus(), rho);
    case PRESSURE:
      return p;
    default:
      break;
  }
  return -p + S[XX + (field - SXX)];    // normal stresses
}

/* ---------------------------------------------------------------------- */

void ComputeSPHExloAtom::compute_peratom()
{
  // the state has values only once a run (or run 0) has set it up
  if (!fix)
    error->all(FLERR,
               "compute {} {}: no values before the first run; use 'run 0' before extracting "
               "them",
               style, id);
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    if (fields.size() == 1) {
      memory->destroy(vector);
      memory->create(vector, nmax, "sph/exlo/atom:vector");
      vector_atom = vector;
    } else {
      memory->destroy(array);
      memory->create(array, nmax, fields.size(), "sph/exlo/atom:array");
      array_atom = array;
    }
  }

  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int nf = fields.size();
  for (int i = 0; i < nlocal; i++) {
    const bool in = (mask[i] & groupbit) && fix->array_atom[i][State::INITIALIZED] != 0.0;
    if (nf == 1)
      vector[i] = in ? value(fields[0], i) : 0.0;
    else
      for (int k = 0; k < nf; k++) array[i][k] = in ? value(fields[k], i) : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSPHExloAtom::memory_usage()
{
  return static_cast<double>(nmax) * fields.size() * sizeof(double);
}
