/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The outline of a layer of particles seen from its axis: the impact face of a Taylor
// bar. Each particle stands for a disk of diameter dx in the plane of the layer. Along
// a ray from the centre the face ends where the ray leaves the last disk it crosses;
// the face radius is the median of that exit radius over rays evenly spread in
// azimuth. The median does not see the corners of a cubic lattice's staircase (half of
// the rays pass between them) nor a single stray particle, which the largest radius
// does: on the undeformed bar the largest radius plus dx/2 reads +2.8 to +7.7 % at 16
// to 4 particles across, the median exit radius within 1 % (unittest/cpp).

#ifndef SPH_EXLO_FOOTPRINT_H
#define SPH_EXLO_FOOTPRINT_H

#include <vector>

namespace SPHExlo_NS {

struct FaceOutline {
  double median_radius = 0.0;    // median over rays of the exit radius
  double min_radius = 0.0;       // smallest and largest exit radius over the rays
  double max_radius = 0.0;
  double max_centre = 0.0;    // largest distance of a particle centre from the axis
  int count = 0;              // particles of the layer
};

// u, v: in-plane coordinates of the particles relative to the axis; diameter: the
// particle spacing dx; nrays >= 4
FaceOutline face_outline(const std::vector<double> &u, const std::vector<double> &v,
                         double diameter, int nrays);

}    // namespace SPHExlo_NS

#endif
