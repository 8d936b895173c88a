/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// compute sph/exlo/footprint: the diameter of the face of a body on a wall (the impact
// face of a Taylor bar), without the bias of the lattice: the median over azimuth of
// the outline of the layer next to the wall (sph_exlo_footprint.h). The largest radius
// is kept beside it, as the measure of earlier versions.

#include "compute_sph_exlo_footprint.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include "sph_exlo_footprint.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

/* ---------------------------------------------------------------------- */

ComputeSPHExloFootprint::ComputeSPHExloFootprint(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), axis(2), wall(0.0), spacing(0.0), layer(0.0), nrays(360)
{
  if (narg < 6) utils::missing_cmd_args(FLERR, "compute sph/exlo/footprint", error);
  if (domain->dimension != 3)
    error->all(FLERR,
               "compute sph/exlo/footprint: needs a 3-D run (dimension {}); in 2-D and "
               "rz the face is measured by its outermost particle",
               domain->dimension);
  if (strcmp(arg[3], "x") == 0)
    axis = 0;
  else if (strcmp(arg[3], "y") == 0)
    axis = 1;
  else if (strcmp(arg[3], "z") == 0)
    axis = 2;
  else
    error->all(FLERR, "compute sph/exlo/footprint: axis must be x, y or z, got {}", arg[3]);
  wall = utils::numeric(FLERR, arg[4], false, lmp);
  spacing = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    error->all(FLERR, "compute sph/exlo/footprint: spacing must be > 0, got {}", arg[5]);
  layer = spacing;

  for (int iarg = 6; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute sph/exlo/footprint {}", arg[iarg]),
                              error);
    if (strcmp(arg[iarg], "layer") == 0) {
      layer = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(layer > 0.0))
        error->all(FLERR, "compute sph/exlo/footprint: layer must be > 0, got {}", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "rays") == 0) {
      nrays = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nrays < 8)
        error->all(FLERR, "compute sph/exlo/footprint: rays must be >= 8, got {}", arg[iarg + 1]);
    } else {
      error->all(FLERR, "compute sph/exlo/footprint: unknown keyword {} (known: layer rays)",
                 arg[iarg]);
    }
  }

  vector_flag = 1;
  size_vector = 6;
  extvector = 0;
  vector = values;
  for (double &v : values) v = 0.0;
}

/* ----------------------------------------------------------------------
   1: diameter (twice the median exit radius), 2: twice the largest centre radius + dx
   (the earlier measure), 3, 4: smallest and largest diameter over the rays, 5: particles
   in the layer, 6: gap between the face and the wall (0 while it touches)
------------------------------------------------------------------------- */

void ComputeSPHExloFootprint::compute_vector()
{
  invoked_vector = update->ntimestep;
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int iu = (axis + 1) % 3, iv = (axis + 2) % 3;

  // the face is the layer next to the lowest particle: the wall's layer while the body
  // touches it, the body's own lowest layer once it has sprung back
  double dmin_local = HUGE_VAL;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) dmin_local = std::fmin(dmin_local, std::fabs(x[i][axis] - wall));
  double dmin = HUGE_VAL;
  MPI_Allreduce(&dmin_local, &dmin, 1, MPI_DOUBLE, MPI_MIN, world);
  if (dmin == HUGE_VAL) {
    for (double &v : values) v = 0.0;
    return;
  }
  const double top = std::fmax(layer, dmin + 0.5 * spacing);

  std::vector<double> u_local, v_local;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && std::fabs(x[i][axis] - wall) < top) {
      u_local.push_back(x[i][iu]);
      v_local.push_back(x[i][iv]);
    }

  const int nmine = static_cast<int>(u_local.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int ntotal = 0;
  for (int p = 0; p < comm->nprocs; p++) {
    offsets[p] = ntotal;
    ntotal += counts[p];
  }
  std::vector<double> u(ntotal), v(ntotal);
  MPI_Allgatherv(u_local.data(), nmine, MPI_DOUBLE, u.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, world);
  MPI_Allgatherv(v_local.data(), nmine, MPI_DOUBLE, v.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, world);

  // the axis through the centroid of the face, so that an off-centre bar is measured too
  double cu = 0.0, cv = 0.0;
  for (int k = 0; k < ntotal; k++) {
    cu += u[k];
    cv += v[k];
  }
  cu /= ntotal;
  cv /= ntotal;
  for (int k = 0; k < ntotal; k++) {
    u[k] -= cu;
    v[k] -= cv;
  }

  const FaceOutline face = face_outline(u, v, spacing, nrays);
  values[0] = 2.0 * face.median_radius;
  values[1] = 2.0 * face.max_centre + spacing;
  values[2] = 2.0 * face.min_radius;
  values[3] = 2.0 * face.max_radius;
  values[4] = face.count;
  values[5] = std::fmax(0.0, dmin - 0.5 * spacing);
}
