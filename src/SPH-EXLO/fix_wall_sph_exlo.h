/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/sph/exlo,FixWallSPHExlo);
// clang-format on
#else

#ifndef LMP_FIX_WALL_SPH_EXLO_H
#define LMP_FIX_WALL_SPH_EXLO_H

#include "fix.h"

#include "sph_exlo_mirror.h"

#include <vector>

namespace LAMMPS_NS {

class FixWallSPHExlo : public Fix, public SPHExlo_NS::MirrorSource {
 public:
  FixWallSPHExlo(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void *extract(const char *, int &) override;

  // planes at the current time, with their force accumulators cleared; called by
  // pair sph/exlo before every force evaluation
  void append_planes(std::vector<SPHExlo_NS::MirrorPlane> &planes) override;

 protected:
  struct Wall {
    int axis, side;
    double origin;          // position at time 'start_time'
    double force[3];        // this rank's share of the force on the wall
  };
  std::vector<Wall> walls;
  double velocity;          // normal velocity of every wall of this fix
  int noslip;
  int bonded;               // 1: mirrors also for material in tension (symmetry plane)
  double start_time;        // simulation time at which the walls were at 'origin'
  double work;              // work done by the material on the walls
  bigint reflected;         // particles put back after slipping through a contact wall

  double current_time() const;
  void check_crossing(bool reflect);
  void check_placement();
  double particle_spacing(int i, double rho0) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
