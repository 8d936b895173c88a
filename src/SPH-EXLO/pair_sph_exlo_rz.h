/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/exlo/rz,PairSPHExloRZ);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_EXLO_RZ_H
#define LMP_PAIR_SPH_EXLO_RZ_H

#include "pair_sph_exlo.h"

namespace LAMMPS_NS {

// Axisymmetric (r-z) variant of pair sph/exlo for dimension 2: x is the radius r >= 0,
// y the axial coordinate z, and the out-of-plane slot zz of every tensor is the hoop
// (theta theta) component. Particles carry ring masses. The material models, the
// state owned by fix sph/exlo, the walls and the forward communication are those of
// the Cartesian style; the pair sums, the images across the axis and the completion
// of the rates are its own.
class PairSPHExloRZ : public PairSPHExlo {
 public:
  PairSPHExloRZ(class LAMMPS *);
  ~PairSPHExloRZ() override;
  void settings(int, char **) override;
  void init_style() override;
  void compute(int, int) override;
  double memory_usage() override;

 protected:
  enum HoopForm { HOOP_EXACT, HOOP_KERNEL };
  int hoop_form;
  int axis_dt;    // time step resolves the hoop oscillation of rings with r < h

  int nmax_rz;
  double *kappa;    // kernel estimate of d(ln eta)/dr, the hoop factor of "hoop kernel"
  double *eta;      // planar density 2 pi r rho

  // an image of a neighbour across the axis and/or a wall normal to z
  struct Image {
    const SPHExlo_NS::MirrorPlane *wall;    // nullptr: no wall reflection
    bool axis;                              // reflected across r = 0
  };
  SPHExlo_NS::MirrorPlane axis_plane;    // the reflection across r = 0

  void prepare_atoms();
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void real_pairs_rz(const Viscosity &);
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void image_pairs(const Viscosity &);
  SPHExlo_NS::PairSide side_rz(int j) const;
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void one_sided(int a, int j, const Image &img, const Viscosity &, double buffer[3][6]);
  void finish_rates_rz();
  void grow_rz_arrays();
  void bind_sums() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
