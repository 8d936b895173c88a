/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/exlo/footprint,ComputeSPHExloFootprint);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPH_EXLO_FOOTPRINT_H
#define LMP_COMPUTE_SPH_EXLO_FOOTPRINT_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeSPHExloFootprint : public Compute {
 public:
  ComputeSPHExloFootprint(class LAMMPS *, int, char **);
  void init() override {}
  void compute_vector() override;

 private:
  int axis;          // 0, 1, 2: the axis normal to the wall
  double wall;       // position of the wall plane on that axis
  double spacing;    // particle spacing dx: the diameter each particle stands for
  double layer;      // thickness of the layer measured, from the wall
  int nrays;         // rays of the median
  double values[6];
};

}    // namespace LAMMPS_NS

#endif
#endif
