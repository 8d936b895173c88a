/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: reflection of particle state across a rigid planar wall
------------------------------------------------------------------------- */

// A wall plane normal to a coordinate axis. The mirror image of a particle has the
// same mass, density, energy and pressure; its deviatoric stress is R S R with R the
// reflection (the shear components with exactly one index along the normal change
// sign); its normal velocity is reflected about the wall velocity (free slip) and,
// for no slip, its tangential velocity is reversed too (Libersky et al. 1993,
// J. Comput. Phys. 109, 67; Randles & Libersky 1996, CMAME 139, 375). A mirror
// plane on its own is a plane of symmetry that also transmits tension (a bonded
// wall). A contact wall holds a particle that is in normal compression or moves
// towards it, and lets go of one in normal tension that does not (rebound): the
// pair of a particle i and the image of a particle j is formed only when the wall
// holds both i and j.
//
// Why both: the mirror images make the material and its reflection one symmetric
// body, whose pairs across the plane are {i, R j} and their reflections {R i, j}. The
// force on i from the image of j and the force on j from the image of i are the two
// halves of one such pair, so they must be formed or dropped together; then the pairs
// of the symmetric body conserve its momentum and energy, and a fixed wall does no
// work. A rule that read only the particle being mirrored kept one half of a pair and
// dropped the other; it pulled particles towards the wall and pumped energy into a
// body resting on it (+458 % of the kinetic energy of the Taylor bar of
// examples/taylor-3d at 1 mm/s, with a wall load down to -4 times its first value).

#ifndef SPH_EXLO_MIRROR_H
#define SPH_EXLO_MIRROR_H

#include <vector>

namespace SPHExlo_NS {

struct MirrorPlane {
  int axis = 2;             // 0, 1, 2 for a plane normal to x, y, z
  int side = 1;             // +1: material above the plane (lo wall), -1: below (hi wall)
  double position = 0.0;    // current coordinate of the plane
  double velocity = 0.0;    // normal velocity of the plane
  bool noslip = false;
  bool bonded = false;        // false: a contact wall, no mirror for material in normal tension
  double *force = nullptr;    // where the force on the wall is accumulated (3 values)
  // with wall friction: per local and ghost atom, the normal force of this wall's mirrors
  // on it (positive when pushed away from the wall), which bounds its friction force;
  // nullptr for a frictionless wall
  double *normal_force = nullptr;

  // the force fi of a mirror on particle i: its reaction acts on the wall
  void tally(int i, const double *fi) const
  {
    for (int k = 0; k < 3; k++) force[k] -= fi[k];
    if (normal_force) normal_force[i] += side * fi[axis];
  }

  // signed distance of a point from the plane, positive on the material side
  double distance(const double *x) const { return side * (x[axis] - position); }

  void mirror_position(const double *x, double *xm) const
  {
    for (int k = 0; k < 3; k++) xm[k] = x[k];
    xm[axis] = 2.0 * position - x[axis];
  }

  void mirror_velocity(const double *v, double *vm) const
  {
    for (int k = 0; k < 3; k++) vm[k] = noslip ? -v[k] : v[k];
    vm[axis] = 2.0 * velocity - v[axis];
  }

  // whether the wall holds a particle: always for a bonded wall; for a contact wall
  // when its normal stress sigma_nn = -p + S_nn is compressive or it moves towards
  // the wall (so nothing passes through). A pair with an image is formed only when
  // the wall holds both of its particles.
  bool holds(double pressure, const double *s, const double *v) const
  {
    if (bonded || (-pressure + s[axis]) <= 0.0) return true;
    return side * (v[axis] - velocity) < 0.0;
  }

  // velocity gradient of the mirror, row-major 3x3: with x' = R x and v' = Q v (+ const)
  // it is Q L R, R the reflection and Q = R for free slip, -I for no slip
  void mirror_gradient(const double *L, double *Lm) const
  {
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        const double q = noslip ? -1.0 : (a == axis ? -1.0 : 1.0);
        const double r = (b == axis) ? -1.0 : 1.0;
        Lm[3 * a + b] = q * L[3 * a + b] * r;
      }
  }

  // gradient correction of the mirror: K maps kernel gradients to corrected ones, and
  // both reflect with R, so K' = R K R
  void mirror_correction(const double *K, double *Km) const
  {
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        Km[3 * a + b] = ((a == axis) != (b == axis) ? -1.0 : 1.0) * K[3 * a + b];
  }

  // Voigt order xx yy zz xy xz yz
  void mirror_stress(const double *s, double *sm) const
  {
    for (int k = 0; k < 6; k++) sm[k] = s[k];
    if (axis == 0) {
      sm[3] = -s[3];
      sm[4] = -s[4];
    } else if (axis == 1) {
      sm[3] = -s[3];
      sm[5] = -s[5];
    } else {
      sm[4] = -s[4];
      sm[5] = -s[5];
    }
  }
};

// Whatever provides mirror planes (fix wall/sph/exlo, or a wall of another shape later).
// The pair styles find every such fix through Fix::extract("sph/exlo:mirror_planes"),
// which returns a pointer to this interface, and ask it for its planes before every
// force evaluation.
class MirrorSource {
 public:
  // the planes at the current time, with their force accumulators cleared
  virtual void append_planes(std::vector<MirrorPlane> &planes) = 0;

 protected:
  ~MirrorSource() = default;    // never deleted through this interface
};

}    // namespace SPHExlo_NS

#endif
