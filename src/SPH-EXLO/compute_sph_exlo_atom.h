/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/exlo/atom,ComputeSPHExloAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPH_EXLO_ATOM_H
#define LMP_COMPUTE_SPH_EXLO_ATOM_H

#include "compute.h"

#include "sph_exlo_interface.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPHExloAtom : public Compute {
 public:
  ComputeSPHExloAtom(class LAMMPS *, int, char **);
  ~ComputeSPHExloAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  enum Field { RHO, PRESSURE, ENERGY, SXX, SYY, SZZ, SXY, SXZ, SYZ, SEQV, EPSP, CS, CL, DAMAGE };
  std::vector<int> fields;
  int nmax;
  double *vector;
  double **array;
  class Fix *fix;    // fix sph/exlo, the owner of the state
  const SPHExlo_NS::MaterialTable *materials;

  double value(int field, int i) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
